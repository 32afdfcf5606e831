#pragma once
// The live state of one DMP execution (the static part is dmp::SkillSpec). Paper eq. 1-3 and 13:
//   tau_e dv/dt = k (g - x) - d v + M f(s),    tau_e dx/dt = v,    s = exp(-alpha t_p / tau)
//   f(s) = s * sum_i phi_i(s) w_i              (w_i: column i of SkillSpec::weights)
// M is the variant's forcing transform (dmp/forcing_transform.hpp). The phase is in closed form in the
// "phase time" t_p. Without phase stopping t_p = t and tau_e = tau. With phase stopping (Ijspeert et al.
// 2013) both slow down with the tracking error e = x_measured - x:
//   tau_e = tau (1 + gain |e|^2),   dt_p/dt = tau / tau_e,
// so a robot held back by contact or a human does not fall behind its skill.
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "dmp/forcing_evaluator.hpp"
#include "dmp/skill_spec.hpp"
#include "dmp/variant.hpp"

namespace dmp {

struct RolloutOptions {
  std::optional<Eigen::VectorXd> start;  ///< default: the skill's demo start
  std::optional<Eigen::VectorXd> goal;   ///< default: the skill's demo goal
  double tau_s = 0;                      ///< duration; 0 = the skill's
  double scale_b = 1, scale_c = 1;       ///< shape scale (width, height); modified variant only
  bool upright_rotation = false;         ///< R_g turns about world z first (3-D; dmp::uprightRotation)
  std::optional<Variant> variant;        ///< default: the skill's
  Integrator integrator = Integrator::rk4;
  double dt_s = 1e-3;  ///< nominal step: checked against the stability limit; rolloutTrajectory's step
  bool run_on = false;  ///< keep going past tau until |g - x| and tau |dx/dt| are below the tolerance
  double convergence_tol_m = 1e-4;
  double max_duration_factor = 3.0;  ///< run-on stops at this many tau in any case
  double phase_stop_gain_per_m2 = 0;  ///< 0 = no phase stopping
};

/// Largest stable step (s) of `integrator` for the linear part of the DMP, from the eigenvalues of its
/// one-step amplification; steps above it make a rollout diverge.
double maxStableStep_s(double k, double d, double tau_s, Integrator integrator);

class Rollout {
 public:
  /// Throws common::InputError (key = the offending option: "start", "goal", "dt_s", "scale", ...).
  Rollout(const SkillSpec& spec, const RolloutOptions& options);
  /// Same, with an explicit forcing matrix M instead of the variant's (for studies such as naive
  /// world-axis scaling, paper Fig. 1b).
  Rollout(const SkillSpec& spec, const RolloutOptions& options, const Eigen::MatrixXd& forcing_matrix);

  /// Advances by dt_s (> 0, at most maxStableStep_s()). Allocates nothing.
  void step(double dt_s);
  /// Same, with the robot's measured position for phase stopping (ignored if the gain is 0).
  void step(double dt_s, const Eigen::VectorXd& measured_position);

  const Eigen::VectorXd& position() const { return x_; }   ///< m
  const Eigen::VectorXd& velocity() const { return xd_; }  ///< m/s
  double phase() const;                                    ///< s in (0, 1]
  double time_s() const { return t_; }                     ///< wall time since start
  double phaseTime_s() const { return t_phase_; }
  bool done() const;
  double tau_s() const { return tau_; }
  double maxStableStep_s() const { return max_dt_; }
  const Eigen::VectorXd& start() const { return start_; }
  const Eigen::VectorXd& goal() const { return goal_; }
  const Eigen::MatrixXd& forcingMatrix() const { return M_; }
  const std::vector<std::string>& warnings() const { return warnings_; }

 private:
  void init(const SkillSpec& spec, const RolloutOptions& options);
  double phaseAt(double phase_time_s) const;  // s(t_p), closed form
  void advance(double dt_s, double tau_factor);

  Eigen::MatrixXd M_;
  ForcingEvaluator forcing_;  // holds M W
  Eigen::VectorXd start_, goal_, x_, xd_;
  // The integrator's state and inputs, padded to whole SIMD registers (zeros beyond D), sized once:
  // position, velocity (normalized time), goal, forcing at the start, middle and end of a step.
  std::vector<double> x_pad_, v_pad_, goal_pad_, f0_, f1_, f2_;
  double cached_f0_time_ = -1;
  double alpha_ = 4, k_ = 0, d_ = 0, tau_ = 1, max_dt_ = 0;
  double phase_rate_per_s_ = 4, inv_tau_ = 1;  // alpha / tau, 1 / tau
  double t_ = 0, t_phase_ = 0;
  Integrator integrator_ = Integrator::rk4;
  bool run_on_ = false;
  double tol_m_ = 1e-4, max_factor_ = 3, gain_ = 0;
  std::vector<std::string> warnings_;
};

/// A sampled rollout; column j of position/velocity is the state at t_s(j).
struct Trajectory {
  std::vector<std::string> columns;
  Eigen::VectorXd t_s;
  Eigen::MatrixXd position, velocity;  ///< D x n
  std::vector<std::string> warnings;
};

/// Integrates from t = 0 with step options.dt_s until done() (the last step is shortened to land on
/// tau exactly when run_on is off). The first sample is the start.
Trajectory rolloutTrajectory(const SkillSpec& spec, const RolloutOptions& options);
/// Same with an explicit forcing matrix (see Rollout).
Trajectory rolloutTrajectory(const SkillSpec& spec, const RolloutOptions& options,
                             const Eigen::MatrixXd& forcing_matrix);

/// Positions (D x n) at the given increasing times, integrating between them in equal substeps no
/// longer than options.dt_s (for comparing with demos sampled at any rate).
Eigen::MatrixXd sampleRollout(const SkillSpec& spec, const RolloutOptions& options,
                              const Eigen::VectorXd& times_s);

}  // namespace dmp
