#include "tasks/wiping/force_controller.hpp"

#include <algorithm>

namespace tasks::wiping {

void NormalForceController::update(double measured_n, double dt_s) {
  const double error_n = spec_.contact_force_n - measured_n;
  depth_m_ = std::clamp(depth_m_ + spec_.admittance_gain_m_per_n_s * error_n * dt_s, min_depth_m_,
                        spec_.max_press_depth_m);
  const double ff = spec_.feedforward ? spec_.contact_force_n + spec_.proportional_gain * error_n : 0.0;
  feedforward_n_ = std::clamp(ff, 0.0, 3.0 * spec_.contact_force_n);
}

}  // namespace tasks::wiping
