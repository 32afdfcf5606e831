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

// Rotation rows of the task inertia are compared with the translation rows over this length (a tool's size),
// so that one damping applies to both in the damped inverse.
constexpr double kTaskLength_m = 0.1;
// Eigenvalues of S J M⁻¹ Jᵀ S (1/kg) below this are treated as singular: the damped inverse caps the
// reflected mass at 1/(2 μ) = 500 kg, far above any arm's away from a singularity (a few kg) and far below
// the unbounded mass at one.
constexpr double kTaskDamping_per_kg = 1e-3;
// The gain of the sensed-force loop against a rigid constraint (see compute): below 1 it is stable, 0.5 leaves
// the margin for a step's delay in the sensor.
constexpr double kConstraintLoopGain = 0.5;

}  // namespace

ArmController::ArmController(const KdlModel& model, const UrdfChain& chain, const RobotSpec& robot,
                             const ImpedanceSpec& impedance, const Eigen::Isometry3d& base_pose, double dt_s,
                             const DesiredInertia& desired)
    : model_(model),
      impedance_(impedance),
      base_(base_pose),
      period_steps_(std::max(1, static_cast<int>(std::lround(1.0 / (robot.controller_rate_hz * dt_s))))),
      lambda_(robot.singularity_damping_m),
      k_null_(robot.null_space_stiffness_nm_per_rad),
      d_null_(robot.null_space_damping_nm_s_per_rad),
      shaping_(robot.inertia_shaping),
      transpose_below_scale_(robot.transpose_below_torque_scale),
      desired_(desired),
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
  minv_jt_.resize(n, 6);
  jt_.resize(n, 6);
  g_.resize(n);
  c_.resize(n);
  tau_.resize(n);
  applied_ = Eigen::VectorXd::Zero(n);
  pipeline_.assign(static_cast<std::size_t>(robot.latency_steps) + 1, Eigen::VectorXd::Zero(n));
}

void ArmController::reset() {
  filtered_.setZero();
  primed_ = false;
  step_ = 0;
  head_ = 0;
}

Eigen::Isometry3d ArmController::flangePose(const Eigen::VectorXd& q) const { return base_ * model_.flangePose(q); }

Eigen::Matrix<double, 6, 1> ArmController::flangeTwist(const Eigen::VectorXd& q, const Eigen::VectorXd& qd) const {
  model_.jacobian(q, twist_jac_);
  return blockRotation(base_.linear()) * (twist_jac_ * qd);
}

void ArmController::worldJacobian(const Eigen::VectorXd& q) {
  model_.jacobian(q, jac_);
  const Eigen::Matrix3d rb = base_.linear();  // to world axes
  for (int c = 0; c < jac_.cols(); ++c) {
    jac_.col(c).head<3>() = rb * Eigen::Vector3d(jac_.col(c).head<3>());
    jac_.col(c).tail<3>() = rb * Eigen::Vector3d(jac_.col(c).tail<3>());
  }
}

void ArmController::taskInertia() {
  joint_ldlt_.compute(mass_);
  jt_ = jac_.transpose();
  minv_jt_ = joint_ldlt_.solve(jt_);
  Eigen::Matrix<double, 6, 6> mobility;
  mobility.noalias() = jac_ * minv_jt_;  // J M⁻¹ Jᵀ
  const Eigen::Matrix<double, 6, 1> s =
      (Eigen::Matrix<double, 6, 1>() << 1, 1, 1, kTaskLength_m, kTaskLength_m, kTaskLength_m).finished();
  mobility = s.asDiagonal() * mobility * s.asDiagonal();
  task_eigen_.compute(mobility);
  Eigen::Matrix<double, 6, 1> inverse = task_eigen_.eigenvalues();
  for (int i = 0; i < 6; ++i) {
    const double sigma = std::max(0.0, inverse[i]);
    inverse[i] = sigma / (sigma * sigma + kTaskDamping_per_kg * kTaskDamping_per_kg);
  }
  lambda_task_.noalias() = task_eigen_.eigenvectors() * inverse.asDiagonal() * task_eigen_.eigenvectors().transpose();
  lambda_task_ = s.asDiagonal() * lambda_task_ * s.asDiagonal();
}

Eigen::Vector2d ArmController::inertiaRatios() {
  // Largest λ with Λ v = λ Λ_d v within the force rows and within the torque rows (Λ_d: the flange's mass, its
  // inertia turned into world axes).
  const Eigen::Matrix3d r = flange_rotation_;
  const Eigen::Matrix3d desired_rot = r * desired_.inertia_kg_m2 * r.transpose();
  lin_eigen_.compute(Eigen::Matrix3d(lambda_task_.topLeftCorner<3, 3>()), Eigen::EigenvaluesOnly);
  rot_eigen_.compute(Eigen::Matrix3d(lambda_task_.bottomRightCorner<3, 3>()), desired_rot, Eigen::EigenvaluesOnly);
  return {lin_eigen_.eigenvalues().maxCoeff() / desired_.mass_kg, rot_eigen_.eigenvalues().maxCoeff()};
}

Eigen::Matrix<double, 6, 6> ArmController::cartesianInertia(const Eigen::VectorXd& q) {
  worldJacobian(q);
  model_.massMatrix(q, mass_);
  taskInertia();
  return lambda_task_;
}

void ArmController::addGravityCoriolis(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, Eigen::VectorXd& tau) {
  if (impedance_.gravity_compensation) {
    model_.gravityTorque(q, g_);
    tau += g_;
  }
  model_.coriolisTorque(q, qd, c_);
  tau += c_;
}

void ArmController::compute(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::Isometry3d& target,
                            const Wrench& feedforward_world, const Wrench& sensed_world, Eigen::VectorXd& tau) {
  const Eigen::Isometry3d pose = flangePose(q);
  worldJacobian(q);
  model_.massMatrix(q, mass_);

  // Stiffness and damping per axis of the set-point frame, in world axes.
  const Eigen::Matrix3d rd = target.linear();
  Wrench e;
  e.head<3>() = target.translation() - pose.translation();
  const Eigen::AngleAxisd rot_error(rd * pose.linear().transpose());
  e.tail<3>() = rot_error.angle() * rot_error.axis();

  bool transpose = !shaping_;
  if (shaping_) {
    flange_rotation_ = pose.linear();
    taskInertia();
    // The free flange's law in the set-point frame, as a velocity change over the period.
    const Wrench twist = jac_ * qd;
    // The sensed wrench is fed back through a first-order filter whose gain keeps the loop stable against a
    // rigid constraint (a contact sticking in friction answers the commanded force within the step): that
    // loop multiplies the last step's force by about −(r − 1), r the largest ratio of Λ to Λ_d (forces and
    // torques apart), so its gain is held at kConstraintLoopGain.
    const Eigen::Vector2d ratios = inertiaRatios();
    for (int block = 0; block < 2; ++block) {
      const double r = ratios[block];
      const double alpha = r <= 1.0 + kConstraintLoopGain ? 1.0 : kConstraintLoopGain / (r - 1.0);
      filtered_.segment<3>(3 * block) += alpha * (sensed_world.segment<3>(3 * block) - filtered_.segment<3>(3 * block));
    }
    const Wrench load = feedforward_world + filtered_;
    const Eigen::Matrix3d inertia_target =
        rd.transpose() * pose.linear() * desired_.inertia_kg_m2 * pose.linear().transpose() * rd;
    const Eigen::Vector3d e_lin = rd.transpose() * e.head<3>(), e_rot = rd.transpose() * e.tail<3>();
    const Eigen::Vector3d v_lin = rd.transpose() * twist.head<3>(), w_rot = rd.transpose() * twist.tail<3>();
    const Eigen::Vector3d f_lin = rd.transpose() * load.head<3>(), f_rot = rd.transpose() * load.tail<3>();
    const double h = period_s_;
    Eigen::Vector3d dv_lin, dv_rot;
    for (int i = 0; i < 3; ++i) {
      const double m = desired_.mass_kg, inertia = inertia_target(i, i);
      dv_lin[i] = h * (impedance_.stiffness_n_per_m[i] * e_lin[i] + f_lin[i]) / m -
                  v_lin[i] * -std::expm1(-h * impedance_.damping_n_s_per_m[i] / m);
      dv_rot[i] = h * (impedance_.stiffness_nm_per_rad[i] * e_rot[i] + f_rot[i]) / inertia -
                  w_rot[i] * -std::expm1(-h * impedance_.damping_nm_s_per_rad[i] / inertia);
    }
    Wrench accel;
    accel.head<3>() = rd * dv_lin / h;
    accel.tail<3>() = rd * dv_rot / h;
    const Wrench task_force = lambda_task_ * accel - filtered_;
    // N τ₀ = τ₀ − Jᵀ Λ J M⁻¹ τ₀ (M⁻¹ Jᵀ is at hand: J M⁻¹ τ₀ = (M⁻¹ Jᵀ)ᵀ τ₀, M symmetric).
    posture_ = k_null_ * (home_ - q) - d_null_ * qd;
    const Wrench through_task = lambda_task_ * (minv_jt_.transpose() * posture_);
    damp_ = posture_;
    damp_.noalias() -= jac_.transpose() * through_task;
    addGravityCoriolis(q, qd, damp_);  // what holds the arm, before the task's share
    bqd_.noalias() = jac_.transpose() * task_force;
    // A far set point asks the light tool for an acceleration the motors cannot give: clipping joint by
    // joint would turn the task force and break the decoupling (the arm swings), so the task torque is
    // scaled as a whole to fit the effort limits (its direction kept, as in Khatib's saturation).
    double scale = 1.0;
    for (int i = 0; i < bqd_.size(); ++i) {
      const double room = std::max(0.0, effort_[i] - std::abs(damp_[i]));
      if (std::abs(bqd_[i]) > room) scale = std::min(scale, room / std::abs(bqd_[i]));
    }
    if (scale < transpose_below_scale_)
      transpose = true;  // see arm_controller.hpp: the transpose law below, for this period
    else
      tau = damp_ + scale * bqd_;
  }
  if (transpose) {
    Eigen::Matrix<double, 6, 6> k = Eigen::Matrix<double, 6, 6>::Zero(), d = k;
    k.topLeftCorner<3, 3>() = rd * impedance_.stiffness_n_per_m.asDiagonal() * rd.transpose();
    k.bottomRightCorner<3, 3>() = rd * impedance_.stiffness_nm_per_rad.asDiagonal() * rd.transpose();
    d.topLeftCorner<3, 3>() = rd * impedance_.damping_n_s_per_m.asDiagonal() * rd.transpose();
    d.bottomRightCorner<3, 3>() = rd * impedance_.damping_nm_s_per_rad.asDiagonal() * rd.transpose();
    tau.noalias() = jac_.transpose() * (k * e + feedforward_world);

    b_.noalias() = jac_.transpose() * d * jac_;
    a_ = mass_ + period_s_ * b_;
    joint_ldlt_.compute(a_);
    bqd_.noalias() = b_ * qd;
    damp_ = joint_ldlt_.solve(bqd_);
    tau.noalias() -= mass_ * damp_;

    addGravityCoriolis(q, qd, tau);  // before the posture, as this law always summed it
    jjt_.noalias() = jac_ * jac_.transpose();
    jjt_.diagonal().array() += lambda_ * lambda_;
    // N = I − Jᵀ (J⁺)ᵀ, J⁺ = Jᵀ (J Jᵀ + λ² I)⁻¹
    task_ldlt_.compute(jjt_);
    jjt_inv_j_ = task_ldlt_.solve(jac_);
    null_.noalias() = -jac_.transpose() * jjt_inv_j_;
    null_.diagonal().array() += 1.0;
    posture_ = k_null_ * (home_ - q) - d_null_ * qd;
    tau.noalias() += null_ * posture_;
  }
  tau = tau.cwiseMax(-effort_).cwiseMin(effort_);
}

const Eigen::VectorXd& ArmController::update(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                             const Eigen::Isometry3d& target, const Wrench& feedforward_world,
                                             const Wrench& sensed_world) {
  const std::size_t slots = pipeline_.size();
  if (step_ % period_steps_ == 0) {
    compute(q, qd, target, feedforward_world, sensed_world, tau_);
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
