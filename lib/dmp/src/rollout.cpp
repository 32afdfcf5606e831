#include "dmp/rollout.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <stdexcept>

#include "common/input_error.hpp"
#include "dmp/forcing_transform.hpp"
#include "fast_exp.hpp"
#include "integration.hpp"
#include "simd.hpp"

namespace dmp {
namespace {

using Complex = std::complex<double>;

common::InputError optionError(const std::string& key, const std::string& message) {
  return common::InputError({"", 0, 0, key}, message);
}

// Spectral radius of one step of the unforced system in normalized time, step h = dt / tau.
double amplification(double k, double d, double h, Integrator integrator) {
  if (integrator == Integrator::rk4) {
    const Complex root = std::sqrt(Complex(d * d - 4 * k, 0));
    double rho = 0;
    for (const Complex lambda : {(-d + root) / 2.0, (-d - root) / 2.0}) {
      const Complex z = h * lambda;
      rho = std::max(rho, std::abs(1.0 + z + z * z / 2.0 + z * z * z / 6.0 + z * z * z * z / 24.0));
    }
    return rho;
  }
  // x' = x + h v',  v' = v + h (-k x - d v)
  const double a = 1 - h * h * k, b = h * (1 - h * d), c = -h * k, e = 1 - h * d;
  const Complex half_trace = (a + e) / 2.0, disc = std::sqrt(Complex(half_trace.real() * half_trace.real() - (a * e - b * c), 0));
  return std::max(std::abs(half_trace + disc), std::abs(half_trace - disc));
}

Eigen::VectorXd pointOrDefault(const std::optional<Eigen::VectorXd>& given, const Eigen::VectorXd& fallback,
                               const char* key) {
  if (!given) return fallback;
  if (given->size() != fallback.size())
    throw optionError(key, "has " + std::to_string(given->size()) + " components, the skill has " +
                               std::to_string(fallback.size()));
  if (!given->allFinite()) throw optionError(key, "must be finite (found NaN or Inf)");
  return *given;
}

}  // namespace

double maxStableStep_s(double k, double d, double tau_s, Integrator integrator) {
  auto stable = [&](double h) { return amplification(k, d, h, integrator) <= 1.0 + 1e-12; };
  double lo = 0, hi = 1e-3;
  while (stable(hi) && hi < 1e3) {
    lo = hi;
    hi *= 2;
  }
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (stable(mid) ? lo : hi) = mid;
  }
  return lo * tau_s;
}

Rollout::Rollout(const SkillSpec& spec, const RolloutOptions& options) {
  init(spec, options);
  try {
    auto transform = forcingTransform(options.variant.value_or(spec.variant), spec.demo_start, spec.demo_goal,
                                      start_, goal_, options.scale_b, options.scale_c, options.upright_rotation);
    M_ = std::move(transform.matrix);
    warnings_ = std::move(transform.warnings);
  } catch (const std::invalid_argument& e) {
    throw optionError("scale", e.what());
  }
  forcing_ = ForcingEvaluator(spec.basis, spec.weights, M_);
}

Rollout::Rollout(const SkillSpec& spec, const RolloutOptions& options, const Eigen::MatrixXd& forcing_matrix) {
  init(spec, options);
  if (forcing_matrix.rows() != spec.dimension() || forcing_matrix.cols() != spec.dimension())
    throw optionError("forcing_matrix", "must be D x D");
  M_ = forcing_matrix;
  forcing_ = ForcingEvaluator(spec.basis, spec.weights, M_);
}

void Rollout::init(const SkillSpec& spec, const RolloutOptions& options) {
  try {
    checkSkill(spec);
  } catch (const std::invalid_argument& e) {
    throw optionError("skill", e.what());
  }
  start_ = pointOrDefault(options.start, spec.demo_start, "start");
  goal_ = pointOrDefault(options.goal, spec.demo_goal, "goal");
  if (!std::isfinite(options.tau_s) || options.tau_s < 0) throw optionError("tau_s", "must be positive (0 = the skill's)");
  tau_ = options.tau_s > 0 ? options.tau_s : spec.tau_s;
  alpha_ = spec.alpha;
  phase_rate_per_s_ = alpha_ / tau_;
  inv_tau_ = 1.0 / tau_;
  k_ = spec.k;
  d_ = spec.d;
  integrator_ = options.integrator;
  max_dt_ = dmp::maxStableStep_s(k_, d_, tau_, integrator_);
  if (!(options.dt_s > 0) || !std::isfinite(options.dt_s)) throw optionError("dt_s", "must be positive");
  if (options.dt_s > max_dt_)
  {
    char buffer[200];
    std::snprintf(buffer, sizeof buffer, "%g s exceeds the %s stability limit %g s for this skill (k, d, tau = %g s)",
                  options.dt_s, toString(integrator_), max_dt_, tau_);
    throw optionError("dt_s", buffer);
  }
  if (!(options.convergence_tol_m > 0)) throw optionError("convergence_tol_m", "must be positive");
  if (!(options.max_duration_factor >= 1)) throw optionError("max_duration_factor", "must be at least 1");
  if (!(options.phase_stop_gain_per_m2 >= 0) || !std::isfinite(options.phase_stop_gain_per_m2))
    throw optionError("phase_stop_gain_per_m2", "must be >= 0");
  run_on_ = options.run_on;
  tol_m_ = options.convergence_tol_m;
  max_factor_ = options.max_duration_factor;
  gain_ = options.phase_stop_gain_per_m2;
  const Eigen::Index D = spec.dimension();
  x_ = start_;
  xd_ = Eigen::VectorXd::Zero(D);
  const auto padded = static_cast<std::size_t>((D + detail::kLanes - 1) / detail::kLanes * detail::kLanes);
  x_pad_.assign(padded, 0.0);
  goal_pad_.assign(padded, 0.0);
  std::copy(x_.data(), x_.data() + D, x_pad_.begin());
  std::copy(goal_.data(), goal_.data() + D, goal_pad_.begin());
  for (auto* buffer : {&v_pad_, &f0_, &f1_, &f2_}) buffer->assign(padded, 0.0);
}

inline double Rollout::phaseAt(double phase_time_s) const {
  return detail::fastExpNonPositive(-phase_rate_per_s_ * phase_time_s);
}

double Rollout::phase() const { return phaseAt(t_phase_); }

bool Rollout::done() const {
  if (t_phase_ < tau_ * (1 - 1e-12)) return false;
  if (!run_on_) return true;
  if (t_phase_ >= max_factor_ * tau_) return true;
  return (goal_ - x_).norm() <= tol_m_ && tau_ * xd_.norm() <= tol_m_;
}


void Rollout::step(double dt_s) { advance(dt_s, 1.0); }

void Rollout::step(double dt_s, const Eigen::VectorXd& measured_position) {
  const double factor = gain_ > 0 ? 1.0 + gain_ * (measured_position - x_).squaredNorm() : 1.0;
  advance(dt_s, factor);
}

void Rollout::advance(double dt_s, double tau_factor) {
  // In phase time the perturbed DMP is the unperturbed one, slowed down: h = dt_p / tau.
  // (Divisions only when phase stopping is slowing the skill: they are a fair part of a step.)
  const bool slowed = tau_factor != 1.0;
  const double dt_phase = slowed ? dt_s / tau_factor : dt_s;
  const double h = dt_phase * inv_tau_;
  const Eigen::Index D = x_.size();
  const int padded = static_cast<int>(x_pad_.size());
  if (cached_f0_time_ != t_phase_) forcing_.evaluate(phaseAt(t_phase_), f0_.data());
  if (integrator_ == Integrator::rk4) {
    forcing_.evaluate(phaseAt(t_phase_ + 0.5 * dt_phase), f1_.data(), phaseAt(t_phase_ + dt_phase), f2_.data());
    detail::rk4Steps(x_pad_.data(), v_pad_.data(), goal_pad_.data(), f0_.data(), f1_.data(), f2_.data(), k_, d_,
                     h, padded);
    f0_.swap(f2_);
    cached_f0_time_ = t_phase_ + dt_phase;
  } else {
    detail::semiImplicitEulerSteps(x_pad_.data(), v_pad_.data(), goal_pad_.data(), f0_.data(), k_, d_, h, padded);
  }
  t_phase_ += dt_phase;
  t_ += dt_s;
  const double inv_tau_e = slowed ? inv_tau_ / tau_factor : inv_tau_;
  for (Eigen::Index r = 0; r < D; ++r) {
    x_[r] = x_pad_[static_cast<std::size_t>(r)];
    xd_[r] = v_pad_[static_cast<std::size_t>(r)] * inv_tau_e;
  }
}

namespace {

// rolloutTrajectory refuses more steps than this (tau / dt, times max_duration_factor with run_on): a
// million steps of a 3-D skill are 56 MB of samples, and 1000 s at the default step.
constexpr long long kMaxRolloutSteps = 1'000'000;

// Both rollouts cost their span over dt, whatever the number of samples they return: a plan above the limit is
// refused before anything is allocated for it.
[[noreturn]] void throwOverStepBudget(double planned_steps, double limit, const std::string& key, const char* what) {
  char buffer[200];
  std::snprintf(buffer, sizeof buffer, "%s would take %.6g steps, above the limit of %.0f steps", what, planned_steps, limit);
  throw optionError(key, buffer);
}

Trajectory integrate(Rollout& rollout, const SkillSpec& spec, const RolloutOptions& options) {
  const Eigen::Index D = spec.dimension();
  std::vector<double> times{0.0}, pos(rollout.position().data(), rollout.position().data() + D), vel(D, 0.0);
  const double tau = rollout.tau_s();
  const double planned = std::ceil((options.run_on ? options.max_duration_factor : 1.0) * tau / options.dt_s);
  if (!(planned <= static_cast<double>(kMaxRolloutSteps))) {  // also true for NaN
    char what[120];
    std::snprintf(what, sizeof what, "the rollout (tau = %g s, steps of %g s)", tau, options.dt_s);
    // At fault: the caller's tau if given, else a step the caller chose, else the skill's own tau (its file).
    const char* key = options.tau_s > 0 ? "tau_s" : options.dt_s != RolloutOptions{}.dt_s ? "dt_s" : "skill.tau_s";
    throwOverStepBudget(planned, static_cast<double>(kMaxRolloutSteps), key, what);
  }
  const auto max_steps = static_cast<long long>(std::ceil(options.max_duration_factor * tau / options.dt_s)) + 2;
  for (long long i = 0; i < max_steps && !rollout.done(); ++i) {
    double dt = options.dt_s;
    if (!options.run_on || rollout.phaseTime_s() < tau) dt = std::min(dt, tau - rollout.phaseTime_s());
    if (dt <= tau * 1e-12) dt = options.dt_s;  // already on tau: only run-on continues
    rollout.step(dt);
    times.push_back(rollout.time_s());
    pos.insert(pos.end(), rollout.position().data(), rollout.position().data() + D);
    vel.insert(vel.end(), rollout.velocity().data(), rollout.velocity().data() + D);
  }
  Trajectory out;
  out.columns = spec.columns;
  const auto n = static_cast<Eigen::Index>(times.size());
  out.t_s = Eigen::Map<const Eigen::VectorXd>(times.data(), n);
  out.position = Eigen::Map<const Eigen::MatrixXd>(pos.data(), D, n);
  out.velocity = Eigen::Map<const Eigen::MatrixXd>(vel.data(), D, n);
  out.warnings = rollout.warnings();
  if (!out.position.allFinite() || !out.velocity.allFinite())
    throw optionError("skill", "the rollout is not finite (NaN or Inf): its weights, start, goal or scale overflow");
  return out;
}

}  // namespace

Trajectory rolloutTrajectory(const SkillSpec& spec, const RolloutOptions& options) {
  Rollout rollout(spec, options);
  return integrate(rollout, spec, options);
}

Trajectory rolloutTrajectory(const SkillSpec& spec, const RolloutOptions& options,
                             const Eigen::MatrixXd& forcing_matrix) {
  Rollout rollout(spec, options, forcing_matrix);
  return integrate(rollout, spec, options);
}

Eigen::MatrixXd sampleRollout(const SkillSpec& spec, const RolloutOptions& options, const Eigen::VectorXd& times_s) {
  Rollout rollout(spec, options);
  // The cost is the span over dt, not the number of samples: one mistyped time (a dropped decimal point)
  // made a 16-row demo a 25 M-step rollout. Allow kMaxRolloutSteps, or 100 steps per sample for long ones.
  if (times_s.size() > 0) {
    const double span_s = times_s(times_s.size() - 1);
    const double planned = std::ceil(span_s / options.dt_s);
    const double limit = std::max(static_cast<double>(kMaxRolloutSteps), 100.0 * static_cast<double>(times_s.size()));
    if (!(planned <= limit)) {
      char what[120];
      std::snprintf(what, sizeof what, "the rollout to %lld samples over %g s (steps of %g s)",
                    static_cast<long long>(times_s.size()), span_s, options.dt_s);
      throwOverStepBudget(planned, limit, "times", what);
    }
  }
  Eigen::MatrixXd out(spec.dimension(), times_s.size());
  double t = 0;
  for (Eigen::Index i = 0; i < times_s.size(); ++i) {
    const double span = times_s(i) - t;
    if (span < 0) throw optionError("times", "sample times must be increasing and >= 0");
    const auto steps = static_cast<int>(std::ceil(span / options.dt_s - 1e-9));
    for (int j = 0; j < steps; ++j) rollout.step(span / steps);
    t = times_s(i);
    out.col(i) = rollout.position();
  }
  return out;
}

}  // namespace dmp
