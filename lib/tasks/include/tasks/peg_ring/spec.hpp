#pragma once
// The static description of a peg-ring experiment (kind "experiment", task "peg_ring"), parsed from
// experiments/*.json. MuJoCo-like split: this is the spec; the live state of a run lives in the trial runner.
// The header common to every task (name, world, tree, skills, seeds, sweep) is tasks/experiment_header.hpp;
// this file is the peg-ring section, which only this task reads.
#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "bls/config.hpp"
#include "common/json_file.hpp"
#include "dmp/skill_spec.hpp"
#include "sim/world_spec.hpp"
#include "tasks/experiment_header.hpp"
#include "tasks/task.hpp"

namespace tasks::peg_ring {

/// `oracle` reads the ring's true centre: a reference floor, never a method (see reference_policies.hpp).
/// `external` forwards to a model the embedding program supplies (external_policy.hpp; the Python module).
enum class PolicyType { Bls, BlsRecursiveRidge, BlsFrozen, Spiral, Random, TorqueDirection, Oracle, External };
const char* policyTypeName(PolicyType type);

struct PolicySpec {
  PolicyType type = PolicyType::Bls;
  /// The BLS of the bls* policies (lib/bls keys). `update` follows the policy type (bls: greville,
  /// bls_rr: recursive_ridge) and `seed` is derived from the run's seed, so the file may not set them.
  bls::Config bls;
  int calibration_directions = 8;        ///< K probes of the paper's Fig. 12 (blue points)
  double calibration_radius_m = 0.002;   ///< at 2 mm from the true centre
  double search_radius_m = 0.005;        ///< the uncertainty disk of `random`, the extent of `spiral`
  double spiral_pitch_m = 0.001;         ///< radial gap between turns; must be <= the clearance
  double spiral_step_m = 0.001;          ///< arc length between successive spiral probes
  double max_correction_m = 0.008;       ///< learned corrections are clipped to this length (safety)
  /// A bls* correction that turns back against the previous step (negative dot product) is clipped to this
  /// fraction of that step's length (1 = off). Near the hole a model that overestimates the distance jumps
  /// across it and back: measured, bls_rr seed 1 insertion 45 alternated between +-1.1-1.4 mm offsets with
  /// 2.2-2.8 mm predictions for all 20 attempts. Halving each reversal turns that into a bisection.
  double reversal_step_ratio = 0.5;
  /// `torque_direction`'s fixed step along the torque-implied direction; the file's default is
  /// calibration_radius_m (the distance of the calibration probes from the centre).
  double torque_step_m = 0.002;
  /// The BLS input: "per_newton" (default) divides the 6-D wrench by its force magnitude (floored at 1 N),
  /// leaving the contact's geometry (force direction, centre-of-pressure lever arm, m); "raw" feeds the
  /// wrench as measured. Every contact settles at the same press force, so |F| carries no information,
  /// and once the BLS z-scores its inputs on the calibration data a near-constant Fz would only amplify noise.
  std::string input_scaling = "per_newton";
  /// What the learned policies see of the wrench (tasks/peg_ring/input_map.hpp): "raw" (default, the paper's
  /// six components through input_scaling and the BLS's z-score), "tool_frame" (the wrench at the peg's tip
  /// on fixed physical scales), "contact_polar" (the tip lever's direction, size and their product).
  std::string inputs = "raw";
  /// The next point of bls* and torque_direction is kept inside the search disk (search_radius_m around the
  /// start point): the cell's workspace limit. false: the ablation without it.
  bool search_disk_clip = true;
  /// What a success teaches (relabel.hpp): "paper" (default, §III.B.4) takes the successful point p* as the
  /// hole; "located_centre" takes the hole's centre that the cell locates after the success with four guarded
  /// moves against the hole's wall (motion.locate; the LocateCentre leaf), and p* when locating fails.
  std::string relabel = "paper";
  /// Not a file key: the peg tip's position in the sensor frame, from the tool description (run.cpp sets it
  /// from the world's tool; the tool_frame and contact_polar maps use it).
  Eigen::Vector3d tool_tip_in_sensor_m = Eigen::Vector3d(0, 0, -0.08);
  /// Not a file key: the run's seed (run.cpp sets it; an external policy's model is told it).
  std::uint64_t run_seed = 0;
};

/// Where the first insertion of a trial starts: uniform over the annulus r in [min, max] around the ring
/// centre ("area": uniform density per area, the default; "radius": r itself uniform).
struct InitialOffsetSpec {
  double min_radius_m = 0.001;
  double max_radius_m = 0.005;
  std::string density = "area";
};

struct TrialsSpec {
  int insertions = 100;    ///< learning trials per run, not counting the table's window
  int max_attempts = 30;   ///< attempt budget per insertion; an exhausted budget counts as max_attempts
  InitialOffsetSpec initial_offset;
};

/// Locating the hole's centre after a success (policy.relabel "located_centre"): the peg, inside the hole,
/// is lifted `lift_m` off the table, then moved in +x, -x, +y and -y in turn by guarded linear moves at
/// constant speed (a controller's "move until contact"), each stopped when the wall's force against the move
/// (F/T sensor, filtered and debounced as the descent's guard, zeroed with the peg hanging free after the lift)
/// exceeds `guard_force_n`; the peg then presses the wall with `press_force_n` (the same force on every wall, so
/// the compliance of the flange and the wall cancels in the midpoints) and after `settle_s` the robot reads its
/// own tip position. The centre is the midpoint of the +-x walls (exact at any y in a circular hole), then of
/// the +-y walls after a move back to the x midpoint. Probing is slow (`speed_m_per_s`) because the ring is
/// free on the table: it slides under about 1 N, and a faster contact shoves it (measured in
/// tests/tasks/locate_centre_test.cpp's world: 0.09-0.31 mm at 20 mm/s and 1.5 N). The second move of an axis
/// starts at a wall, the drawing's 2 mm diametral clearance from the other, so it covers `approach_m` at
/// `fast_speed_m_per_s` first (the lift and the moves back to the midpoints are fast too). A probe that finds no
/// wall within `max_travel_m` fails the locate.
struct LocateSpec {
  double guard_force_n = 0.5;
  double press_force_n = 0.3;
  double speed_m_per_s = 0.005;
  double fast_speed_m_per_s = 0.02;
  double approach_m = 0.0015;   ///< 0.5 mm short of the drawing's 2 mm diametral clearance
  double max_travel_m = 0.003;  ///< longer than the 2 mm diametral clearance of the 38 mm peg in the 40 mm hole
  double lift_m = 0.001;
  double settle_s = 0.02;
};

/// The contact approach of the descent (motion.contact_approach; off when speed_m_per_s is 0, the flange's
/// experiments): as a cobot's force mode lands (a speed-limited move until contact, then the force target
/// ramped in), the set point leaves the approach point, approach_height_m above the ring's NOMINAL top, in a
/// straight line at `speed_m_per_s` down to `below_top_m` under that top; the descent skill takes it from there
/// when nothing was touched (the peg is in the hole). The contact speed then bounds the impact the arm's
/// reflected mass brings (results/peg_ring_arm/README.md). When the guard trips, the set point moves to the
/// press point (press_force_n / k_z below the contact) over `press_ramp_s` instead of at once, so the force
/// rises from the guard to the press without the step's overshoot (a set point already below the press point,
/// the tracking lag of the skill's faster landing on the table under the hole, goes there at once).
struct ContactApproachSpec {
  double speed_m_per_s = 0.0;
  /// More than guard / k_z (0.6 mm) plus the guard's delay at that speed: the force builds over this travel.
  double below_top_m = 0.002;
  double press_ramp_s = 0.0;
  /// 0 (default): in the hole the skill runs to the descent's goal and lands on the table at its own speed.
  /// > 0: the skill stops this far above the table's nominal top (the hole's floor) and a move at
  /// `speed_m_per_s` lands the peg there, as on the ring's top, so the in-hole press settles before the decision.
  double above_floor_m = 0.0;
  bool on() const { return speed_m_per_s > 0; }
};

/// The motion of one attempt, in the ring's nominal frame (z up from the ring's top face).
struct MotionSpec {
  double approach_height_m = 0.01;  ///< peg tip above the ring's top face while moving between points
  double insert_depth_m = 0.012;    ///< commanded tip depth below the ring's top face at the end of the descent
  double transfer_duration_s = 0.25;
  double descend_duration_s = 0.35;
  double retract_duration_s = 0.2;
  double settle_s = 0.08;           ///< the wrench is averaged over this window after contact settles
  /// When the guard trips, the set point moves to press_force_n / k_z below the measured tip, so every
  /// contact settles at the same press force wherever (and however fast) it happened.
  double press_force_n = 6.0;
  double attempt_timeout_s = 3.0;   ///< an attempt that neither contacts nor ends is a failure
  /// Shape scales (b, c) of eq. 13 per skill. The descent and the retreat are straight (0, 0): only the
  /// demo's speed profile along the axis is kept, since a lateral wiggle of the demo would be a
  /// millimetre-size error at the hole; the transfer keeps its arc (1, 1).
  Eigen::Vector2d transfer_shape_scale{1.0, 1.0};
  Eigen::Vector2d descend_shape_scale{0.0, 0.0};
  Eigen::Vector2d retract_shape_scale{0.0, 0.0};
  LocateSpec locate;  ///< used only with policy.relabel "located_centre"
  ContactApproachSpec contact_approach;
};

/// Sensing as in the paper: contact when |f| > h1, success when |f - f_d| < h2. The wrench distance uses
/// torques divided by `torque_length_m`, so both halves are in newtons. The guard and the timeout read the
/// mean of the last `filter_window_s` of samples, and the guard trips only after that mean has stayed above
/// h1 for `debounce_s`; the success test reads the mean over the settle window (motion.settle_s / 2).
/// The force rule alone cannot tell a peg resting flat on the ring's top near the annulus' outer edge from
/// an inserted one (measured at the realistic sensor: |f - f_d| = 1.77 N for a peg on the rim 5 mm off,
/// up to 1.84 N for inserted pegs pressed against the wall): the success test also asks that the tip, by the
/// robot's own kinematics, is `success_depth_m` below the ring's nominal top face (0 = the force rule only).
/// `success_rule` depth drops the force rule: on an arm the wrench at rest carries its joints' friction, and
/// |f - f_d| then overlaps for inserted and not inserted pegs (results/peg_ring_arm/README.md).
enum class SuccessRule {
  Force,  ///< "force": the paper's |f - f_d| < h2 after contact, and the depth check if success_depth_m > 0
  Depth,  ///< "depth": contact and the depth check alone (needs success_depth_m > 0)
};

struct SensingSpec {
  double contact_threshold_n = 2.0;   ///< h1
  double success_threshold_n = 3.0;   ///< h2
  double torque_length_m = 0.019;
  double filter_window_s = 0.005;     ///< moving average of the guard and the timeout decision
  double debounce_s = 0.003;          ///< the guard's crossing must hold this long
  double success_depth_m = 0.0015;    ///< the tip must be this far below the ring's nominal top to succeed
  SuccessRule success_rule = SuccessRule::Force;
  /// The fixture check: a success is taken only at a point within this distance of the insertion's start
  /// point (the robot's belief of the hole). Within 30 mm of the belief (the ring's 35 mm outer radius less
  /// the 5 mm uncertainty of the belief) the peg stands on the ring or in its hole, so a depth success there
  /// is in the hole; beyond, the peg can stand on the table beside the ring, as deep as in the hole. This
  /// keeps the success test independent of policy.search_disk_clip (0 = off).
  double success_max_offset_m = 0.03;
  /// Re-tare when unloaded: the mean of the first retare_s of every insertion (the peg hanging still above
  /// the start point) is subtracted from the insertion's readings, as a cell re-tares between insertions
  /// (0 = off: only the world's own tare at its start).
  double retare_s = 0.0;
  /// An attempt whose flange was off its commanded xy by more than this when the guard tripped (a push: the
  /// robot's own encoders against its command) is marked disturbed and not learned (0 = off). At the trip, not
  /// before: the transfer's tracking lag reaches 1.3 mm early in an undisturbed descent and has decayed by then.
  double disturbance_tracking_m = 0.0;
};

const char* successRuleName(SuccessRule rule);

/// The robot's own errors, each drawn from the run's seed and logged (0 = off). Commanded flange positions
/// land with the arm's pose repeatability (ISO 9283 RP, quoted as ± the 3σ radius: N(0, (RP/3)²) per axis,
/// drawn anew for every commanded point, i.e. each attempt's transfer). The peg sits in the gripper off the
/// flange axis by an offset uniform in a disk of `grasp_offset_m` and tilted by an angle uniform in
/// [0, `grasp_tilt_rad`] about a uniformly random horizontal axis: drawn once per insertion (a new grasp),
/// and once for the whole calibration. The robot does not know any of them.
struct RobotErrorSpec {
  double repeatability_m = 0.0;
  double grasp_offset_m = 0.0;
  double grasp_tilt_rad = 0.0;
};

/// An event of a disturbance profile. `every`/`first` select the insertions it hits (insertion index i
/// with i >= first and (i - first) % every == 0); `attempt` is the 1-based attempt during which it starts.
struct DisturbanceSpec {
  enum class Type { FlangePush, RingBump, SensorDrift };
  Type type = Type::FlangePush;
  int first = 0;
  int every = 1;
  int attempt = 1;
  double start_s = 0.0;       ///< after the attempt starts
  double duration_s = 0.0;
  Eigen::Vector3d force_n = Eigen::Vector3d::Zero();          ///< flange_push
  Eigen::Vector3d displacement_m = Eigen::Vector3d::Zero();   ///< ring_bump
  Eigen::Matrix<double, 6, 1> rate_per_s = Eigen::Matrix<double, 6, 1>::Zero();  ///< sensor_drift (N/s, N·m/s)
};
const char* disturbanceTypeName(DisturbanceSpec::Type type);

struct TableSpec {
  std::vector<int> checkpoints{0, 5, 10, 20, 50, 100};
  int window = 5;  ///< a checkpoint c averages insertions [c, c + window)
};

/// The three skills of the task (fitted DMPs from experiments/skills; header roles transfer, descend, retract).
struct Skills {
  dmp::SkillSpec transfer;  ///< arc between insertion points at approach height
  dmp::SkillSpec descend;   ///< vertical insertion
  dmp::SkillSpec retract;   ///< back up to approach height
};

/// One group's validated peg-ring experiment: the header (TaskSpec::header) and the task's section.
struct PegRingSpec : TaskSpec {
  PolicySpec policy;
  TrialsSpec trials;
  MotionSpec motion;
  SensingSpec sensing;
  RobotErrorSpec robot;
  std::vector<DisturbanceSpec> disturbances;
  std::string disturbance_profile = "nominal";
  TableSpec table;
  /// Loaded once from the header's files by parsePegRingSpec (empty after parsePegRingDocument): every run
  /// and every trial of the group builds from these.
  sim::WorldSpec world;
  Skills skills;

  /// Insertions run per seed: the learning trials plus the last checkpoint's window.
  int totalInsertions() const;
};

/// The document alone: the header and the peg-ring section, validated; the files are only checked to exist.
/// Throws common::InputError naming the file and key path.
PegRingSpec parsePegRingDocument(const ExperimentSource& source);

/// The document and every file it names, loaded and checked against the task (the world has a ring and a
/// peg, the skills read, the tree builds from this task's nodes, the tree's period is a whole number of
/// physics steps): what Task::parse returns and a run uses.
PegRingSpec parsePegRingSpec(const ExperimentSource& source);

/// loadExperimentSource + parsePegRingSpec.
PegRingSpec loadPegRingSpec(const std::string& path, const std::vector<std::string>& overrides = {});

/// Physics steps per tick of the tree. Throws common::InputError naming bt_rate_hz when the tree's period
/// is not a whole number of the world's steps.
int stepsPerTick(const ExperimentHeader& header, const sim::WorldSpec& world);

}  // namespace tasks::peg_ring
