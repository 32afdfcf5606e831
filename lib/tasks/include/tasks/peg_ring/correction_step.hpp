#pragma once
// The step rules of a policy that predicts corrections (the BLS policies and the external one): the
// correction is clipped to policy.max_correction_m; one that turns back against the previous step is clipped to
// policy.reversal_step_ratio of that step (a bisection instead of an oscillation across the hole); and with
// policy.search_disk_clip the next point stays inside the search disk around the insertion's start point.
#include <Eigen/Core>

#include "tasks/peg_ring/spec.hpp"

namespace tasks::peg_ring {

struct CorrectionStep {
  Eigen::Vector2d start_m = Eigen::Vector2d::Zero();
  Eigen::Vector2d last_step_m = Eigen::Vector2d::Zero();  ///< this insertion's previous step (0 before any)

  void begin(const Eigen::Vector2d& start_point_m) {
    start_m = start_point_m;
    last_step_m.setZero();
  }
  /// The next insertion point after a failure at `point_m` given the model's `correction_m`.
  Eigen::Vector2d next(const PolicySpec& spec, const Eigen::Vector2d& point_m, const Eigen::Vector2d& correction_m);
};

}  // namespace tasks::peg_ring
