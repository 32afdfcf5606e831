#pragma once
// Joint-torque Cartesian impedance at the flange (Bullet-free), in one of two forms (RobotSpec::inertia_shaping).
//
// Operational-space impedance (inertia_shaping true). The tool is made to behave like the free
// flange: a rigid body of the flange's and tool's mass m_d and inertia I_d (Λ_d) on the impedance spring and
// damper, whatever the links behind it weigh. Per axis i of the set-point frame, the velocity change wanted
// over the control period h is the free flange's (impedance_law.hpp):
//   Δv_i = h (K_i e_i + f_i) / m_i − v_i (1 − exp(−h D_i / m_i)),   f = f_ff + f_ext,
// a = Δv / h, and the torque realises it through the arm's own Cartesian inertia Λ = (J M⁻¹ Jᵀ)⁻¹ (Khatib's
// operational-space formulation; M from KDL with the tool as payload):
//   τ = Jᵀ (Λ a − f_ext) + g(q) + c(q, q̇) + N (K_n (q_home − q) − D_n q̇),
// with f_ext the wrist F/T sensor's latest reading (the wrench the tool exerts on the flange, world axes).
// Then Λ ẍ = (Λ a − f_ext) + f_ext = Λ a: the links' reflected mass never meets the contact, because the
// sensed contact wrench is fed back (inertia shaping needs a force measurement; without one the closed loop
// keeps Λ; lib/sim/README.md gives the references). A load that bypasses the sensor (a push on the
// flange link, joint friction) meets Λ Λ_d⁻¹ K instead of K. The J̇ q̇
// term of the task acceleration is left out (it scales with the squared speed: below 1e-3 m/s² at the
// tasks' 0.1 m/s). Λ is a damped inverse: A = S J M⁻¹ Jᵀ S (S = diag(1, 1, 1, ℓ, ℓ, ℓ), ℓ = 0.1 m, so that
// the rotation rows compare with the translation rows) is inverted through its eigenvalues σ as
// σ / (σ² + μ²), which is 1/σ away from singular directions and falls to 0 in them (no force is asked
// where the arm cannot move). N = I − Jᵀ Λ J M⁻¹ is the dynamically consistent null-space projector: the
// posture torque changes no task acceleration.
//
// Jacobian-transpose impedance (inertia_shaping false, the default; what Franka's
// cartesian_impedance_example_controller does): τ = Jᵀ (K e + f_ff) − M (M + h B)⁻¹ B q̇ + g + c + N (K_n (q_home − q) −
// D_n q̇), B = Jᵀ D J taken implicitly over h (an explicit Jᵀ D J q̇ blows up on the wrist's small inertia), N = I − Jᵀ
// J⁺ᵀ with the damped least-squares J⁺ = Jᵀ (J Jᵀ + λ² I)⁻¹. The tool then carries the arm's Λ into every contact.
//
// Fallback (robot key transpose_below_torque_scale s_min > 0): when the operational-space torque would have to be
// scaled below s_min, the period uses the Jacobian-transpose law. Near a wrist singularity (arm7 folded close to
// its base, joint 6 near π) Λ's rotation rows reach thousands of times Λ_d, the whole task torque is scaled to a
// few percent, and the arm, held by gravity compensation alone, coasts into the table; the transpose law needs no Λ.
//
// τ is clipped to the joints' effort limits. A new τ is computed every 1/controller_rate_hz and held in
// between (zero-order hold); with latency n it is applied n physics steps after its measurement.
#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <vector>

#include "kdl_model.hpp"
#include "sim/world.hpp"

namespace sim::detail {

/// The rigid body the operational-space law makes the tool behave like (flange axes, about the flange origin).
struct DesiredInertia {
  double mass_kg = 1;
  Eigen::Matrix3d inertia_kg_m2 = Eigen::Matrix3d::Identity() * 1e-3;
};

class ArmController {
 public:
  ArmController(const KdlModel& model, const UrdfChain& chain, const RobotSpec& robot, const ImpedanceSpec& impedance,
                const Eigen::Isometry3d& base_pose, double dt_s, const DesiredInertia& desired = {});

  /// The torque to apply at this physics step, given the measured state (q, q̇) of this step and the wrist
  /// sensor's latest wrench (world axes, about the flange origin; read only by the operational-space law).
  const Eigen::VectorXd& update(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::Isometry3d& target,
                                const Wrench& feedforward_world, const Wrench& sensed_world);
  /// Forgets held and delayed torques (after the arm was moved by a reset).
  void reset();
  /// The flange pose and twist (world) of state (q, q̇), from the model.
  Eigen::Isometry3d flangePose(const Eigen::VectorXd& q) const;
  Eigen::Matrix<double, 6, 1> flangeTwist(const Eigen::VectorXd& q, const Eigen::VectorXd& qd) const;
  /// The arm's Cartesian inertia at the flange origin, world axes: (J M⁻¹ Jᵀ)⁻¹ as the law uses it (damped).
  Eigen::Matrix<double, 6, 6> cartesianInertia(const Eigen::VectorXd& q);

 private:
  void compute(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::Isometry3d& target,
               const Wrench& feedforward_world, const Wrench& sensed_world, Eigen::VectorXd& tau);
  void addGravityCoriolis(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, Eigen::VectorXd& tau);
  void worldJacobian(const Eigen::VectorXd& q);
  /// Λ from jac_ and mass_ (joint_ldlt_ holds M's factorisation afterwards; minv_jt_ = M⁻¹ Jᵀ).
  void taskInertia();
  /// The largest ratio of Λ to Λ_d (generalised eigenvalue) in the force rows and in the torque rows, from
  /// lambda_task_ and flange_rotation_.
  Eigen::Vector2d inertiaRatios();

  const KdlModel& model_;
  ImpedanceSpec impedance_;
  Eigen::Isometry3d base_;
  double period_s_;
  int period_steps_;
  double lambda_;
  double k_null_, d_null_;
  bool shaping_;
  double transpose_below_scale_;
  DesiredInertia desired_;
  Eigen::VectorXd home_, effort_;
  // Scratch, sized once: no allocation per step.
  mutable Jacobian jac_, twist_jac_;
  Eigen::MatrixXd mass_, b_, a_, null_, minv_jt_, jt_;
  Eigen::Matrix<double, 6, Eigen::Dynamic> jjt_inv_j_;
  Eigen::VectorXd g_, c_, tau_, bqd_, damp_, posture_;
  Eigen::Matrix<double, 6, 6> jjt_, lambda_task_;
  Eigen::LDLT<Eigen::MatrixXd> joint_ldlt_;
  Eigen::LDLT<Eigen::Matrix<double, 6, 6>> task_ldlt_;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>> task_eigen_;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> lin_eigen_;
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::Matrix3d> rot_eigen_;
  Eigen::Matrix3d flange_rotation_ = Eigen::Matrix3d::Identity();
  Wrench filtered_ = Wrench::Zero();       ///< the sensed wrench as the law feeds it back
  std::vector<Eigen::VectorXd> pipeline_;  ///< ring of latency + 1 torques
  std::size_t head_ = 0;
  long long step_ = 0;
  bool primed_ = false;
  Eigen::VectorXd applied_;
};

}  // namespace sim::detail
