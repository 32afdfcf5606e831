#include "impedance_law.hpp"

#include <cmath>

namespace sim::detail {

Impulse impedanceImpulse(const ImpedanceSpec& spec, const Eigen::Isometry3d& target, const FlangeState& state,
                         double dt_s) {
  const Eigen::Matrix3d rd = target.linear();
  const Eigen::Vector3d e_lin = rd.transpose() * (target.translation() - state.pose.translation());
  const Eigen::Vector3d v_lin = rd.transpose() * state.velocity_m_per_s;
  const Eigen::AngleAxisd rot_error(rd * state.pose.linear().transpose());
  const Eigen::Vector3d e_rot = rd.transpose() * (rot_error.angle() * rot_error.axis());
  const Eigen::Vector3d w_rot = rd.transpose() * state.angular_velocity_rad_per_s;
  const Eigen::Matrix3d inertia_target = rd.transpose() * state.inertia_kg_m2 * rd;

  Eigen::Vector3d j_lin, j_rot;
  for (int i = 0; i < 3; ++i) {
    const double m = state.mass_kg, inertia = inertia_target(i, i);
    j_lin[i] = dt_s * spec.stiffness_n_per_m[i] * e_lin[i] -
               m * v_lin[i] * -std::expm1(-dt_s * spec.damping_n_s_per_m[i] / m);
    j_rot[i] = dt_s * spec.stiffness_nm_per_rad[i] * e_rot[i] -
               inertia * w_rot[i] * -std::expm1(-dt_s * spec.damping_nm_s_per_rad[i] / inertia);
  }
  return {rd * j_lin, rd * j_rot};
}

}  // namespace sim::detail
