#pragma once
// Skill 3's control along the table normal n (world z): hybrid position/force control on an
// impedance-controlled flange. In the table plane the flange tracks the stroke DMP through its
// impedance; along n it is force-controlled by two terms on the measured normal force F_m (the F/T
// sensor's reading, positive when the table pushes the pad up):
//
//   feed-forward  F_ff = F_d + k_p (F_d − F_m),  clamped to [0, 3 F_d]      (pressing force along −n)
//   admittance    d(depth)/dt = k_a (F_d − F_m),  depth clamped to [−h, depth_max]
//
// where depth is how far the impedance set point lies below the table top. Quasi-statically the contact
// force is F = F_ff + K_n (z_pad − z_set); the feed-forward supplies F_d at once and the integrator
// moves the set point until the spring term carries whatever the feed-forward misses (friction
// moments, sensor bias, the tool's dynamics), so the steady-state force error is zero. With the
// one-step sensing delay the proportional term is stable for k_p < 1; the integral loop's rate is
// K_n k_a (5000 N/m · 0.004 m/(N·s) = 20 s⁻¹ by default).
#include "tasks/wiping/spec.hpp"

namespace tasks::wiping {

class NormalForceController {
 public:
  explicit NormalForceController(const ForceSpec& spec, double min_depth_m = -0.05)
      : spec_(spec), min_depth_m_(min_depth_m) {}

  /// Starts regulating from the current set-point depth (m below the table top).
  void reset(double depth_m) { depth_m_ = depth_m; feedforward_n_ = spec_.feedforward ? spec_.contact_force_n : 0; }
  /// One control step with the measured normal force (N).
  void update(double measured_n, double dt_s);

  double depth_m() const noexcept { return depth_m_; }
  double feedforward_n() const noexcept { return feedforward_n_; }
  const ForceSpec& spec() const noexcept { return spec_; }

 private:
  ForceSpec spec_;
  double min_depth_m_;
  double depth_m_ = 0;
  double feedforward_n_ = 0;
};

}  // namespace tasks::wiping
