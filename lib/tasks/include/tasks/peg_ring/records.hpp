#pragma once
// What a peg-ring run records: one header per run, one TrialRecord per insertion with every attempt.
// These are the rows of runs/<run-id>.jsonl (see record_json.hpp); the summary is computed from them.
#include <cstdint>
#include <string>
#include <vector>

#include "tasks/peg_ring/types.hpp"

namespace tasks::peg_ring {

struct AttemptRecord {
  Eigen::Vector2d point_m = Eigen::Vector2d::Zero();  ///< commanded insertion point, world xy
  Wrench wrench = Wrench::Zero();                     ///< the wrench the decision used (after any drift)
  bool contact = false;           ///< |f| > h1 seen during the descent
  bool detected_success = false;  ///< the success test's decision (sensing.success_rule: force, or depth alone)
  double wrench_distance_n = 0;   ///< |f − f_d| with torques over torque_length_m
  bool inserted = false;          ///< ground truth, for evaluation only
  double insertion_depth_m = 0;   ///< ground truth: tip depth below the ring's top face
  Eigen::Vector2d ring_center_m = Eigen::Vector2d::Zero();  ///< ground truth at the decision
  bool has_next = false;          ///< the policy proposed a next point (failed attempts)
  Eigen::Vector2d next_point_m = Eigen::Vector2d::Zero();
  bool has_prediction = false;    ///< a model-based policy's correction of this wrench
  Eigen::Vector2d prediction_m = Eigen::Vector2d::Zero();
  double end_time_s = 0;          ///< trial time when the attempt ended
  /// The arm's repeatability error of this attempt's commanded point (robot model; logged when on).
  Eigen::Vector3d flange_error_m = Eigen::Vector3d::Zero();
  bool disturbed = false;  ///< the cell saw the descent disturbed (not learned; logged when true)
  /// With the disturbance guard on: the largest xy tracking error of the descent before contact and the one at
  /// the guard's trip (m; logged when the guard is on).
  double tracking_max_m = 0;
  double tracking_at_contact_m = 0;
};

/// How the peg sat in the gripper (robot model): offset off the flange axis, tilt as a rotation vector
/// (its xy components; horizontal axis times angle).
struct Grasp {
  Eigen::Vector2d offset_m = Eigen::Vector2d::Zero();
  Eigen::Vector2d tilt_rad = Eigen::Vector2d::Zero();
  bool isZero() const { return offset_m.isZero() && tilt_rad.isZero(); }
};

struct DisturbanceEvent {
  std::string type;  ///< flange_push | ring_bump | sensor_drift
  int attempt = 0;
  double time_s = 0;
  Eigen::Vector3d vector = Eigen::Vector3d::Zero();  ///< force (N) or displacement (m)
};

struct TrialRecord {
  int insertion = 0;
  Eigen::Vector2d ring_center_m = Eigen::Vector2d::Zero();  ///< ground truth at the start
  Eigen::Vector2d start_point_m = Eigen::Vector2d::Zero();
  Grasp grasp;            ///< the insertion's grasp error (robot model)
  bool success = false;   ///< force-based success within the budget
  bool inserted = false;  ///< ground truth at the end
  int attempts = 0;       ///< attempts used; max_attempts when the budget ran out
  std::vector<AttemptRecord> attempt_log;
  std::vector<DisturbanceEvent> disturbances;
  int model_samples = 0;  ///< training samples in the policy's model after this trial's update
  /// Greville's new-direction branch (eq. 19, c != 0) taken by the run's updates so far (logged when > 0).
  int model_new_directions = 0;
  /// policy.relabel located_centre: the centre the cell located after the success (robot's kinematics), or
  /// that locating failed; the simulated time it took (s). Logged only when locating ran.
  bool located = false;
  Eigen::Vector2d located_centre_m = Eigen::Vector2d::Zero();
  bool locate_failed = false;
  double locate_time_s = 0;
  long long steps = 0;
  double sim_time_s = 0;
  std::string error;      ///< a physics failure of this trial (the run goes on); empty when fine
};

struct RunHeader {
  std::string experiment;
  std::string group;
  std::string run_id;
  std::uint64_t seed = 0;
  std::string policy;
  std::vector<AttemptObservation> calibration;  ///< the K probes (point relative to the true centre, wrench)
  Grasp calibration_grasp;                      ///< the grasp error during calibration (robot model)
  Wrench success_wrench = Wrench::Zero();       ///< f_d
  long long calibration_steps = 0;
  double calibration_sim_time_s = 0;
};

/// tasks::runId (task.hpp): the id of a run's files.
std::string runId(const std::string& group, std::uint64_t seed);

}  // namespace tasks::peg_ring
