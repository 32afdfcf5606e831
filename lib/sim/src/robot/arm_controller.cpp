#include "arm_controller.hpp"

#include <algorithm>
#include <cmath>

namespace sim::detail {
namespace {

Eigen::Matrix<double, 6, 6> blockRotation(const Eigen::Matrix3d& r) {
  Eigen::Matrix<double, 6, 6> out = Eigen::Matrix<double, 6, 6>::Zero();
  out.topLeftCorner<3, 3>() = r;
  out.bottomRightCorner<3, 3>() = r;
  return out;
}

}  // namespace

ArmController::ArmController(const KdlModel& model, const UrdfChain& chain, const RobotSpec& robot,
                             const ImpedanceSpec& impedance, const Eigen::Isometry3d& base_pose, double dt_s)
    : model_(model),
      impedance_(impedance),
      base_(base_pose),
      period_steps_(std::max(1, static_cast<int>(std::lround(1.0 / (robot.controller_rate_hz * dt_s))))),
      lambda_(robot.singularity_damping_m),
      k_null_(robot.null_space_stiffness_nm_per_rad),
      d_null_(robot.null_space_damping_nm_s_per_rad),
      joint_ldlt_(model.dof()) {
  const int n = model.dof();
  period_s_ = period_steps_ * dt_s;
  home_ = Eigen::VectorXd::Zero(n);
  for (int i = 0; i < n && i < static_cast<int>(robot.home_joint_positions_rad.size()); ++i)
    home_[i] = robot.home_joint_positions_rad[static_cast<std::size_t>(i)];
  effort_.resize(n);
  int j = 0;
  for (const auto& link : chain.links)
    if (link.moving()) effort_[j++] = link.max_effort;
  jac_.resize(6, n);
  twist_jac_.resize(6, n);
  jjt_inv_j_.resize(6, n);
  bqd_.resize(n);
  damp_.resize(n);
  posture_.resize(n);
  mass_.resize(n, n);
  b_.resize(n, n);
  a_.resize(n, n);
  null_.resize(n, n);
  g_.resize(n);
  c_.resize(n);
  tau_.resize(n);
  applied_ = Eigen::VectorXd::Zero(n);
  pipeline_.assign(static_cast<std::size_t>(robot.latency_steps) + 1, Eigen::VectorXd::Zero(n));
}

void ArmController::reset() {
  primed_ = false;
  step_ = 0;
  head_ = 0;
}

Eigen::Isometry3d ArmController::flangePose(const Eigen::VectorXd& q) const { return base_ * model_.flangePose(q); }

Eigen::Matrix<double, 6, 1> ArmController::flangeTwist(const Eigen::VectorXd& q, const Eigen::VectorXd& qd) const {
  model_.jacobian(q, twist_jac_);
  return blockRotation(base_.linear()) * (twist_jac_ * qd);
}

void ArmController::compute(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::Isometry3d& target,
                            const Wrench& feedforward_world, Eigen::VectorXd& tau) {
  const Eigen::Isometry3d pose = flangePose(q);
  model_.jacobian(q, jac_);
  const Eigen::Matrix3d rb = base_.linear();  // to world axes
  for (int c = 0; c < jac_.cols(); ++c) {
    jac_.col(c).head<3>() = rb * Eigen::Vector3d(jac_.col(c).head<3>());
    jac_.col(c).tail<3>() = rb * Eigen::Vector3d(jac_.col(c).tail<3>());
  }

  // Stiffness and damping per axis of the set-point frame, in world axes.
  const Eigen::Matrix3d rd = target.linear();
  Eigen::Matrix<double, 6, 6> k = Eigen::Matrix<double, 6, 6>::Zero(), d = k;
  k.topLeftCorner<3, 3>() = rd * impedance_.stiffness_n_per_m.asDiagonal() * rd.transpose();
  k.bottomRightCorner<3, 3>() = rd * impedance_.stiffness_nm_per_rad.asDiagonal() * rd.transpose();
  d.topLeftCorner<3, 3>() = rd * impedance_.damping_n_s_per_m.asDiagonal() * rd.transpose();
  d.bottomRightCorner<3, 3>() = rd * impedance_.damping_nm_s_per_rad.asDiagonal() * rd.transpose();
  Wrench e;
  e.head<3>() = target.translation() - pose.translation();
  const Eigen::AngleAxisd rot_error(rd * pose.linear().transpose());
  e.tail<3>() = rot_error.angle() * rot_error.axis();
  tau.noalias() = jac_.transpose() * (k * e + feedforward_world);

  model_.massMatrix(q, mass_);
  b_.noalias() = jac_.transpose() * d * jac_;
  a_ = mass_ + period_s_ * b_;
  joint_ldlt_.compute(a_);
  bqd_.noalias() = b_ * qd;
  damp_ = joint_ldlt_.solve(bqd_);
  tau.noalias() -= mass_ * damp_;

  if (impedance_.gravity_compensation) {
    model_.gravityTorque(q, g_);
    tau += g_;
  }
  model_.coriolisTorque(q, qd, c_);
  tau += c_;

  jjt_.noalias() = jac_ * jac_.transpose();
  jjt_.diagonal().array() += lambda_ * lambda_;
  // N = I − Jᵀ (J⁺)ᵀ, J⁺ = Jᵀ (J Jᵀ + λ² I)⁻¹
  task_ldlt_.compute(jjt_);
  jjt_inv_j_ = task_ldlt_.solve(jac_);
  null_.noalias() = -jac_.transpose() * jjt_inv_j_;
  null_.diagonal().array() += 1.0;
  posture_ = k_null_ * (home_ - q) - d_null_ * qd;
  tau.noalias() += null_ * posture_;

  tau = tau.cwiseMax(-effort_).cwiseMin(effort_);
}

const Eigen::VectorXd& ArmController::update(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                             const Eigen::Isometry3d& target, const Wrench& feedforward_world) {
  const std::size_t slots = pipeline_.size();
  if (step_ % period_steps_ == 0) {
    compute(q, qd, target, feedforward_world, tau_);
  }
  if (!primed_) {  // after a reset there is no older torque: start from the first one
    for (auto& slot : pipeline_) slot = tau_;
    primed_ = true;
  }
  // pipeline_[head_] holds the torque measured `latency` steps ago.
  pipeline_[head_] = tau_;
  head_ = (head_ + 1) % slots;
  applied_ = pipeline_[head_];
  ++step_;
  return applied_;
}

}  // namespace sim::detail
