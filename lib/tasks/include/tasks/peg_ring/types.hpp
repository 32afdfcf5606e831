#pragma once
// Small value types shared by the peg-ring policies, trial loop and logs.
#include <Eigen/Core>

namespace tasks::peg_ring {

using Wrench = Eigen::Matrix<double, 6, 1>;  ///< force (N) then torque (N·m), sensor frame

/// What the robot itself knows after an attempt: where it tried (its own commanded point) and what it felt.
struct AttemptObservation {
  Eigen::Vector2d point_m = Eigen::Vector2d::Zero();  ///< insertion point, world xy
  Wrench wrench = Wrench::Zero();                     ///< contact wrench
  /// The cell saw this attempt disturbed (sensing.disturbance_tracking_m: the flange was off its commanded xy
  /// when the guard tripped); its wrench is not learned.
  bool disturbed = false;
  /// A successful attempt after which the cell located the hole's centre (policy.relabel located_centre): the
  /// centre by the robot's own kinematics, from guarded moves against the hole's wall. The labels use it
  /// instead of this attempt's point.
  bool located = false;
  Eigen::Vector2d located_centre_m = Eigen::Vector2d::Zero();
};

/// A training sample of the policy: contact wrench -> correction towards the hole (world xy).
struct LabelledSample {
  Wrench wrench = Wrench::Zero();
  Eigen::Vector2d correction_m = Eigen::Vector2d::Zero();
};

}  // namespace tasks::peg_ring
