#pragma once
// The static description of a tabletop-wiping experiment (paper §III.A): an experiment file with
// "kind": "experiment" and "task": "wiping", parsed with unknown keys rejected. The header every experiment has
// is tasks/experiment_header.hpp; this file is the wiping section, which only this task reads. The live state
// of a run is in WipingController and the runner. Paths in the file are relative to the file's folder;
// `--set key=value` overrides apply to the experiment document and, under `world.`, to the world's.
//
// The task has three parameters, as in the paper: the start point, the end point and (implied by
// them) the direction of cleaning. Parts are clean when they lie past the end line on the table.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "common/json_file.hpp"
#include "dmp/skill_spec.hpp"
#include "sim/world_spec.hpp"
#include "tasks/experiment_header.hpp"
#include "tasks/task.hpp"
#include "tasks/wiping/part_detection.hpp"

namespace tasks::wiping {

/// Where and which way to sweep. The sweep frame: origin `start_m`, axis "along" towards `end_m`,
/// axis "lateral" = z × along. The end zone is along >= |end - start| (on the table).
struct CleaningSpec {
  Eigen::Vector2d start_m{0.30, 0.0};
  Eigen::Vector2d end_m{0.75, 0.0};
  double overshoot_m = 0.01;        ///< strokes end this far past the end line (pad centre)
  double start_clearance_m = 0.01;  ///< the pad lands this far behind the rearmost part of its lane
};

/// Skills 1 and 2 (pure displacement) and the timing of skill 3.
struct MotionSpec {
  double hover_height_m = 0.03;         ///< pad bottom above the table between strokes
  double transfer_height_scale = 2.0;   ///< c of L(1, c) for skill 1 (the paper scales by 2)
  /// Skill 1's R_g turns about the table normal first (dmp::uprightRotation), so that its arc stays above the
  /// table for a transfer heading opposite the demonstration's; false: the minimal rotation (eq. 6-9).
  bool upright_transfer = false;
  double transfer_speed_m_per_s = 0.4;  ///< skill 1 duration = max(min_duration, distance / speed)
  double retreat_speed_m_per_s = 0.2;   ///< skill 2 (leave the table, return to the track)
  double min_duration_s = 0.3;
  double stroke_speed_m_per_s = 0.15;   ///< skill 3: tau = stroke length / speed
  double approach_speed_m_per_s = 0.05; ///< skill 3: descent of the set point towards the table
  double contact_speed_m_per_s = 0.01;  ///< ... and, in the last slow_zone_m above it, until contact
  double slow_zone_m = 0.005;
  double arrive_tolerance_m = 0.004;    ///< a displacement skill ends when the pad is this close to its goal
  double settle_timeout_s = 1.5;        ///< ... or this long after its DMP ended
  /// With this > 0, a displacement skill ends only once the pad is also slower than this (m/s): the stroke's
  /// approach, which starts where the pad is, then does not inherit the transfer's descent.
  double arrive_speed_m_per_s = 0;
  /// With this > 0, skill 1's duration is stretched so that its DMP's peak speed stays below this (m/s): a
  /// short transfer's arc otherwise climbs and falls at up to 1.5 m/s (the duration follows the chord only).
  double transfer_max_speed_m_per_s = 0;
  double stroke_phase_stop_gain_per_m2 = 2e4;  ///< DMP phase stopping on the in-plane tracking error
};

/// Hybrid control of skill 3 along the table normal (see force_controller.hpp).
struct ForceSpec {
  double contact_force_n = 10.0;            ///< F_d
  double contact_threshold_n = 3.0;         ///< approach ends (contact) above this normal force
  double admittance_gain_m_per_n_s = 0.004; ///< k_a: set-point depth rate per newton of force error
  double proportional_gain = 0.5;           ///< k_p: feed-forward correction per newton of error
  bool feedforward = true;                  ///< add F_d along −n as a feed-forward force
  double max_press_depth_m = 0.02;          ///< the set point never goes deeper below the table
  double settle_s = 0.15;                   ///< force statistics skip this long after each contact
  /// A landing contact found higher than this above the table top is an object on it (a part the camera placed
  /// elsewhere or missed), not the table: the stroke lifts clear of it and lands behind it (0: off, the pad
  /// then wipes on top of the part).
  double max_landing_height_m = 0;
};

/// A condition on tracking deviation halts a stroke; skill 2 brings the pad back to the track.
struct RecoverySpec {
  double deviation_threshold_m = 0.02;  ///< pad centre vs the stroke's reference, in the table plane
};

/// A human drag during wiping (the paper's red areas): when stroke `stroke` (1-based) has covered
/// `progress` of its length, a hand pulls the flange `displacement_m` (world frame) away over
/// `duration_s` through a spring, then lets go.
struct DragSpec {
  int stroke = 1;
  double progress = 0.5;
  double duration_s = 0.8;
  Eigen::Vector3d displacement_m{0.0, 0.12, 0.03};
  double stiffness_n_per_m = 20000.0;
};

/// Where the tree's knowledge of the parts comes from: the world's depth camera through PartDetector, or,
/// as a labelled upper bound only, the simulator's truth ("oracle").
enum class PerceptionSource { camera, oracle };

struct PerceptionSpec {
  PerceptionSource source = PerceptionSource::camera;
  DetectionSpec detection;      ///< part_size_m comes from the world's parts
  double match_gate_m = 0.015;  ///< scoring: a detection farther than this from every true part is false
  /// Object permanence: a part perceived before and not detected now is kept where it was while the image
  /// cannot see that spot (see PartPerception).
  bool remember_hidden_parts = true;
};

/// The three skills (header roles skill1_transfer, skill2_retreat, skill3_stroke).
struct Skills {
  dmp::SkillSpec s1, s2, s3;
};

/// One group's validated wiping experiment: the header (TaskSpec::header) and the task's section.
struct WipingSpec : TaskSpec {
  double max_sim_time_s = 90.0;
  double path_sample_period_s = 0.01;  ///< the end-effector path in the run log
  CleaningSpec cleaning;
  MotionSpec motion;
  ForceSpec force;
  RecoverySpec recovery;
  std::vector<DragSpec> disturbances;
  PerceptionSpec perception;
  /// What the run log holds besides the result: sweeps of many runs turn these off to stay small.
  bool log_tick_trace = true;   ///< every BT transition and node count
  bool log_detections = true;   ///< one record per camera frame
  /// Loaded once from the header's files by parseWipingSpec (empty after parseWipingDocument): every run of
  /// the group builds from these.
  sim::WorldSpec world;
  Skills skills;
};

/// The document alone: the header and the wiping section, validated; the files are only checked to exist.
/// Throws common::InputError naming the file and key.
WipingSpec parseWipingDocument(const ExperimentSource& source);

/// The document and every file it names, loaded and checked against the task (the world is a tabletop with a
/// wiper and parts, and a camera unless perception is the oracle; skills 1 and 2 are 3-D, the stroke 2-D or
/// 3-D; the tree builds from this task's nodes): what Task::parse returns and a run uses.
WipingSpec parseWipingSpec(const ExperimentSource& source);

/// loadExperimentSource + parseWipingSpec.
WipingSpec loadWipingSpec(const std::string& path, const std::vector<std::string>& overrides = {});

}  // namespace tasks::wiping
