#pragma once
// The Cartesian impedance law of the flange, as an impulse over one step (Bullet-free).
#include <Eigen/Geometry>

#include "sim/world_spec.hpp"

namespace sim::detail {

struct FlangeState {
  Eigen::Isometry3d pose;              ///< flange frame (mount face), world
  Eigen::Vector3d velocity_m_per_s;    ///< of the flange-frame origin
  Eigen::Vector3d angular_velocity_rad_per_s;
  double mass_kg;                      ///< flange + tool: what the impulse accelerates
  Eigen::Matrix3d inertia_kg_m2;       ///< flange + tool about the flange COM, world axes
};

struct Impulse {
  Eigen::Vector3d linear_n_s = Eigen::Vector3d::Zero();   ///< at the flange-frame origin
  Eigen::Vector3d angular_nm_s = Eigen::Vector3d::Zero();
};

/// Per axis i of the set-point frame, with position error e (rotation error: the rotation vector of
/// R_d Rᵀ) and velocity v, the impulse over a step h is
///   J_i = h K_i e_i − m_i v_i (1 − exp(−h D_i / m_i)),
/// the spring explicit (so a static contact sees exactly K e) and the damper as the exact decay of
/// the free velocity over the step, which equals h D_i v_i for h D_i ≪ m_i and can never reverse v
/// (stable at any damping). m_i is the mass (or the inertia about axis i) of flange plus tool.
Impulse impedanceImpulse(const ImpedanceSpec& spec, const Eigen::Isometry3d& target, const FlangeState& state,
                         double dt_s);

}  // namespace sim::detail
