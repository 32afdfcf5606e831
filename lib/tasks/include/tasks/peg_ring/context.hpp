#pragma once
// The live state of a peg-ring run that the behavior-tree leaves act on: the world, the motion being
// tracked, the sensing of the current descent, the policy, and the record of the trial in progress.
// Nodes stay thin; what an attempt does lives here, so calibration runs the very same descent.
#include <memory>
#include <vector>

#include "common/random.hpp"
#include "dmp/skill_spec.hpp"
#include "sim/world.hpp"
#include "tasks/peg_ring/spec.hpp"
#include "tasks/peg_ring/guarded_motion.hpp"
#include "tasks/peg_ring/policy.hpp"
#include "tasks/peg_ring/records.hpp"
#include "tasks/peg_ring/wrench_window.hpp"
#include "tasks/recording/trial_files.hpp"
#include "tasks/recording/trial_recording.hpp"

namespace tasks::peg_ring {

enum class DescentState { Running, ConcludedContact, ConcludedNoContact };

class PegRingContext {
 public:
  PegRingContext(const PegRingSpec& spec, const sim::WorldSpec& world_spec, const Skills& skills, Policy& policy);

  // --- the world of the current trial (owned here; replaced per trial and by a ring bump) ---
  void setWorld(std::unique_ptr<sim::World> world);
  sim::World& world() { return *world_; }
  /// Trial time (s): continues across world rebuilds within a trial.
  double now() const { return time_offset_s_ + world_->time_s(); }
  /// Run time (s) for the sensor-drift profile: all simulated time of the run so far.
  double runTime() const { return run_time_offset_s_ + now(); }
  /// Starts a trial (or a calibration probe: record null). `robot_seed` feeds the arm's repeatability draws.
  void beginTrial(TrialRecord* record, std::uint64_t robot_seed);
  /// How the peg sits in the gripper until the next call (robot model; see RobotErrorSpec).
  void setGrasp(const Grasp& grasp);
  /// Puts the flange at rest where the robot believes the tip is above `xy` at approach height.
  void resetAbove(const Eigen::Vector2d& xy);
  /// Adds the trial's simulated time to the run clock (call once per finished trial or calibration).
  void endTrial();

  /// One physics step: the motion's set point to the flange, Bullet step, sensor sample (+ drift), the
  /// filter window, settle-window averaging. Allocation-free.
  void physicsStep();
  long long steps() const { return steps_; }

  /// Frames of the trial go to `recorder` (nullptr: off) at its rate, from the trial clock (recording.cpp).
  void setRecorder(TrialRecorder* recorder) { recorder_ = recorder; }
  /// The channels recordFrame() fills, for a recorder of this world's bodies.
  static std::vector<RecordChannel> recordChannels(const sim::World& world);

  // --- motions (all of the peg tip, world frame) ---
  double ringTopZ() const { return ring_top_z_m_; }
  Eigen::Vector3d approachPoint(const Eigen::Vector2d& xy) const;
  /// Where the robot believes its tip is: the measured flange plus the nominal tool, without the errors it
  /// cannot know (repeatability, grasp). The true tip is the world's (ground truth).
  Eigen::Vector3d measuredTip() const;
  void startTransfer();  ///< to the approach point above target()
  void startRetract();   ///< straight up to approach height at the current point
  void startDescent();   ///< guarded descent at target(); resets the sensing of the attempt
  /// Where the descent stands at this BT tick; a concluded descent has a decision wrench.
  DescentState updateDescent();
  bool motionFinished() const { return motion_.finished(); }
  void stopMotion() { motion_.stop(); }
  bool atApproachPoint() const;

  // --- the attempt's decision and bookkeeping ---
  const Eigen::Vector2d& target() const { return target_xy_m_; }
  void setTarget(const Eigen::Vector2d& xy) { target_xy_m_ = xy; }
  const Wrench& decisionWrench() const { return decision_wrench_; }
  bool decisionContact() const { return decision_contact_; }
  /// Records the concluded attempt (force decision and ground truth); returns the force decision.
  bool concludeAttempt();
  bool lastAttemptSucceeded() const { return last_success_; }
  int attempts() const { return static_cast<int>(observations_.size()); }
  const std::vector<AttemptObservation>& observations() const { return observations_; }
  /// Asks the policy for the next point after the last (failed) attempt and makes it the target.
  void realign();

  // --- locating the hole's centre after a success (policy.relabel located_centre; motion.locate) ---
  enum class LocateState { Off, Running, Located, Failed };
  /// Whether the experiment locates the centre after a success (else the LocateCentre leaf is a no-op).
  bool locatesCentre() const { return spec_.policy.relabel == "located_centre"; }
  /// Starts the four guarded wall moves from where the successful descent holds the peg.
  void startLocate();
  /// Where locating stands; Located puts the centre on the last observation (and the trial record).
  LocateState updateLocate();
  /// The located centre, by the robot's own kinematics (world xy of its believed tip).
  const Eigen::Vector2d& locatedCentre() const { return locate_.centre_m; }

  void setSuccessWrench(const Wrench& f_d) { success_wrench_ = f_d; }
  const Wrench& successWrench() const { return success_wrench_; }
  const PegRingSpec& spec() const { return spec_; }
  const sim::WorldSpec& worldSpec() const { return world_spec_; }
  Policy& policy() { return policy_; }
  TrialRecord* record() { return record_; }

 private:
  /// The flange pose the arm reaches when commanded to put the (believed) tip at `tip`: nominal pose plus
  /// the current repeatability error and the grasp's offset and tilt.
  Eigen::Isometry3d flangeCommand(const Eigen::Vector3d& tip) const;
  /// The believed tip of the current set point.
  Eigen::Vector3d commandedTip() const;
  /// A new repeatability error for a new commanded point.
  void drawFlangeError();
  Wrench readSensor() const;
  void recordFrame();
  /// (Re)starts the guarded descent from `from` and the sensing of the attempt, its clock included.
  void beginDescent(const Eigen::Vector3d& from);
  /// The descent skill from `from` to the attempt's goal, guarded (the whole descent without a contact approach).
  void startDescendSkill(const Eigen::Vector3d& from);
  /// Where a descent ends: the target's xy at the insertion depth below the ring's nominal top.
  Eigen::Vector3d insertedGoal() const;
  /// One physics step of locating (phase changes at the servo rate, as a controller's guarded move).
  void stepLocate();
  /// A straight move of the tip set point to `goal` at constant speed; guarded against the wall when `guarded`.
  void startLocateMove(const Eigen::Vector3d& goal, double speed_m_per_s, bool guarded);
  /// The force the wall puts on the tool against the probing direction (the guard's signal), in N.
  double locateGuardSignal() const;

  const PegRingSpec& spec_;
  const sim::WorldSpec& world_spec_;
  const Skills& skills_;
  Policy& policy_;
  std::unique_ptr<sim::World> world_;
  double time_offset_s_ = 0;
  double run_time_offset_s_ = 0;
  long long steps_ = 0;
  double ring_top_z_m_ = 0;
  Eigen::Vector3d tip_offset_m_ = Eigen::Vector3d::Zero();  ///< flange origin to tip, flange frame
  Eigen::Matrix<double, 6, 1> drift_per_s_ = Eigen::Matrix<double, 6, 1>::Zero();
  // robot model (errors the robot does not know)
  common::Random robot_rng_{0};
  Eigen::Vector3d flange_error_m_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d grasp_offset_m_ = Eigen::Vector3d::Zero();
  Eigen::Matrix3d grasp_rotation_ = Eigen::Matrix3d::Identity();

  GuardedMotion motion_;
  Eigen::Vector2d target_xy_m_ = Eigen::Vector2d::Zero();
  Wrench wrench_ = Wrench::Zero();  ///< latest sensor sample as the robot reads it (after the re-tare)
  // re-tare of this trial (sensing.retare_s)
  Wrench tare_ = Wrench::Zero();
  Wrench tare_sum_ = Wrench::Zero();
  int tare_count_ = 0;
  double tare_start_s_ = 0;
  bool tare_ready_ = true;
  double descent_tracking_m_ = 0;  ///< largest xy tracking error of this descent before contact
  double contact_tracking_m_ = 0;  ///< xy tracking error when the guard tripped
  WrenchWindow filtered_;           ///< the last sensing.filter_window_s of samples
  int guard_debounce_steps_ = 1;
  // sensing of the current descent
  double descent_start_s_ = 0;
  double contact_time_s_ = -1;
  bool approaching_ = false;  ///< in the speed-limited part of the descent (motion.contact_approach)
  bool to_floor_ = false;     ///< in the hole, the skill's part above the floor (contact_approach.above_floor_m)
  double motion_end_s_ = -1;
  Wrench average_sum_ = Wrench::Zero();
  int average_count_ = 0;
  Wrench decision_wrench_ = Wrench::Zero();
  bool decision_contact_ = false;
  DescentState descent_ = DescentState::Running;

  struct LocateRun {
    enum class Phase { Idle, Lift, Approach, Probe, Press, Recentre, Done, Failed };
    Phase phase = Phase::Idle;
    int probe = 0;             ///< 0..3: +x, -x, +y, -y
    double wait_from_s = -1;   ///< when the current motion finished or pressed the wall
    double start_s = 0;        ///< trial time when locating started
    double wall_m[4] = {0, 0, 0, 0};  ///< the tip's x (probes 0, 1) or y (2, 3) at each wall
    Eigen::Vector2d centre_m = Eigen::Vector2d::Zero();
    Wrench zero = Wrench::Zero();  ///< the reading with the peg hanging free after the lift
  };
  LocateRun locate_;

  Wrench success_wrench_ = Wrench::Zero();
  bool last_success_ = false;
  std::vector<AttemptObservation> observations_;
  TrialRecord* record_ = nullptr;

  TrialRecorder* recorder_ = nullptr;
  int active_skill_ = 0;  ///< recorded: 0 none, 1 transfer, 2 descend, 3 retract
  BodyPoseScratch body_poses_;
  std::vector<sim::ContactForce> contact_forces_;
};

}  // namespace tasks::peg_ring
