#pragma once
// Learning a skill from one or more demonstrations. Each demo i is smoothed (dmp/demo.hpp), gets its
// own duration tau_i and phase s = exp(-alpha t / tau_i), and its forcing target
//   f_i(t) = tau_i^2 xdd - k (g_i - x) + d tau_i xd.
// The model is f_i(t) ~= M_i s sum_l phi_l(s) w_l, where M_i is the variant's transform from the first
// (reference) demo's start/goal to demo i's (identity for the reference itself), so demos recorded
// with different starts and goals inform one skill. Methods:
//   lwr:   per basis l, min_w sum_t psi_l(s_t) |f_t - s_t M_t w|^2 (Schaal's locally weighted regression,
//          closed form; identical to the usual w_l = sum psi s f / sum psi s^2 for a single demo)
//   ceres: min_W sum_t rho(|f_t - M_t s phi(s_t) W|^2) + lambda n |W|^2 with rho = Huber(delta) or the
//          identity (ceres::DynamicAutoDiffCostFunction, one residual block per sample, warm start lwr)
//   ceres_trajectory: min_W sum_i sum_t |x_i(t; W) - x_demo_i(t)|^2 + lambda n |W - W_0|^2 / k^2, where
//          x_i(t; W) is the RK4 rollout itself (autodiff through the integrator), W_0 the ceres fit.
// Every method reports per-demo position RMSE and maximum error of the final rollout vs the raw demo.
#include <string>
#include <vector>

#include "common/enum_names.hpp"

#include "dmp/demo.hpp"
#include "dmp/skill_spec.hpp"

namespace dmp {

enum class FitMethod { lwr, ceres, ceres_trajectory };
/// "ceres-trajectory" is an older spelling, still read (skill files written before it was renamed).
inline constexpr common::EnumNames<FitMethod, 4> kFitMethodNames{{{FitMethod::lwr, "lwr"},
                                                                  {FitMethod::ceres, "ceres"},
                                                                  {FitMethod::ceres_trajectory, "ceres_trajectory"},
                                                                  {FitMethod::ceres_trajectory, "ceres-trajectory"}}};
const char* toString(FitMethod method);
FitMethod parseFitMethod(const std::string& name);  ///< throws std::invalid_argument

struct FitOptions {
  FitMethod method = FitMethod::ceres;
  Variant variant = Variant::modified;
  int basis_count = 30;
  double alpha = 4.0;
  double d = 25.0;
  double k = 0;           ///< 0 = d^2 / 4 (critical damping)
  double overlap = 0.5;   ///< psi_i at the neighbouring center
  double regularization = 1e-6;  ///< lambda (dimensionless)
  double huber_delta = 0;        ///< Huber threshold on the forcing residual (m); 0 = off; ceres only
  SmoothingOptions smoothing;
  int max_iterations = 50;
  double integration_dt_s = 2e-3;  ///< largest RK4 step for the trajectory fit and the reports
};

/// Throws common::InputError for bad demos (naming the file) or bad options (key = option name).
SkillSpec fitSkill(const std::vector<Demo>& demos, const FitOptions& options);

/// Per-demo errors of `spec` against prepared demos (rollout with each demo's start, goal and tau).
std::vector<DemoFitReport> evaluateFit(const SkillSpec& spec, const std::vector<PreparedDemo>& demos,
                                       double integration_dt_s);

}  // namespace dmp
