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
/// R_d Rᵀ) and velocity v, the impulse over a step h uses implicit damping for stability at any gain:
///   J_i = h (K_i e_i − D_i v_i) / (1 + h D_i / m_i),
/// which is h (K_i e_i − D_i v_i⁺) with v⁺ = v + J/m the velocity after the step.
Impulse impedanceImpulse(const ImpedanceSpec& spec, const Eigen::Isometry3d& target, const FlangeState& state,
                         double dt_s);

}  // namespace sim::detail
