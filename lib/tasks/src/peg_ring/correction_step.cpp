#include "tasks/peg_ring/correction_step.hpp"

#include "tasks/peg_ring/policy.hpp"

namespace tasks::peg_ring {

Eigen::Vector2d CorrectionStep::next(const PolicySpec& spec, const Eigen::Vector2d& point_m,
                                     const Eigen::Vector2d& correction_m) {
  Eigen::Vector2d step = clipCorrection(correction_m, spec.max_correction_m);
  if (step.dot(last_step_m) < 0) step = clipCorrection(step, spec.reversal_step_ratio * last_step_m.norm());
  const Eigen::Vector2d next =
      spec.search_disk_clip
          ? Eigen::Vector2d(start_m + clipCorrection(point_m + step - start_m, spec.search_radius_m))
          : Eigen::Vector2d(point_m + step);
  last_step_m = next - point_m;
  return next;
}

}  // namespace tasks::peg_ring
