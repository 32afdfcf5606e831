#include "dmp/fit.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "common/input_error.hpp"
#include "dmp/forcing_transform.hpp"
#include "dmp/rollout.hpp"
#include "forcing_samples.hpp"

namespace dmp {
namespace {

constexpr double kCloseEndsFraction = 1e-3;

common::InputError optionError(const std::string& key, const std::string& message) {
  return common::InputError({"", 0, 0, key}, message);
}

void checkOptions(const FitOptions& o) {
  if (o.basis_count < 2) throw optionError("basis", "needs at least 2 basis functions, got " + std::to_string(o.basis_count));
  if (!(o.alpha > 0) || !std::isfinite(o.alpha)) throw optionError("alpha", "must be positive");
  if (!(o.d > 0) || !std::isfinite(o.d)) throw optionError("d", "must be positive");
  if (!(o.k >= 0) || !std::isfinite(o.k)) throw optionError("k", "must be positive (0 = d^2/4)");
  if (!(o.overlap > 0 && o.overlap < 1)) throw optionError("overlap", "must be in (0, 1)");
  if (!(o.regularization >= 0) || !std::isfinite(o.regularization)) throw optionError("regularization", "must be >= 0");
  if (!(o.huber_delta >= 0) || !std::isfinite(o.huber_delta)) throw optionError("huber", "must be >= 0");
  if (!(o.smoothing.window_s >= 0)) throw optionError("smoothing_window_s", "must be >= 0");
  if (o.max_iterations < 1) throw optionError("max_iterations", "must be at least 1");
  if (!(o.integration_dt_s > 0)) throw optionError("integration_dt_s", "must be positive");
}

// The basis count sizes every fit's matrices, and bases beyond the samples are constrained by the
// regularization alone: the shortest demo bounds it (but a coarse demo may still take the usual 30 to
// 100, which ceres_trajectory fits through the integrated path).
void checkBasisCount(const FitOptions& o, const std::vector<Demo>& demos) {
  Eigen::Index fewest = demos.front().t_s.size();
  for (const Demo& demo : demos) fewest = std::min(fewest, demo.t_s.size());
  const Eigen::Index most = std::max<Eigen::Index>(100, fewest);
  if (o.basis_count > most)
    throw optionError("basis", std::to_string(o.basis_count) + " basis functions for a demo of " + std::to_string(fewest) +
                                   " samples: at most " + std::to_string(most) + " (the samples, or 100)");
}

void checkDemos(const std::vector<Demo>& demos) {
  if (demos.empty()) throw optionError("demos", "need at least one demonstration");
  for (const Demo& demo : demos) {
    const common::InputLocation where{demo.source, 0, 0, ""};
    if (demo.t_s.size() < 3) throw common::InputError(where, "need at least 3 samples");
    if (static_cast<std::size_t>(demo.position.rows()) != demo.columns.size() || demo.position.cols() != demo.t_s.size())
      throw common::InputError(where, "positions do not match the columns and times");
    if (demo.columns != demos.front().columns) {
      std::string mine, first;
      for (const auto& c : demo.columns) mine += (mine.empty() ? "" : ",") + c;
      for (const auto& c : demos.front().columns) first += (first.empty() ? "" : ",") + c;
      throw common::InputError(where, "columns (" + mine + ") differ from the first demo's (" + first + ")");
    }
    if (!demo.t_s.allFinite() || !demo.position.allFinite()) throw common::InputError(where, "NaN or Inf in the samples");
    for (Eigen::Index i = 1; i < demo.t_s.size(); ++i)
      if (!(demo.t_s(i) > demo.t_s(i - 1))) throw common::InputError(where, "time must be strictly increasing");
  }
}

}  // namespace

const char* toString(FitMethod method) { return common::enumName(kFitMethodNames, method); }
FitMethod parseFitMethod(const std::string& name) {
  return common::parseEnumOrThrow(kFitMethodNames, name, "fit method");
}

std::vector<DemoFitReport> evaluateFit(const SkillSpec& spec, const std::vector<PreparedDemo>& demos,
                                       double integration_dt_s) {
  std::vector<DemoFitReport> reports;
  for (const PreparedDemo& demo : demos) {
    RolloutOptions options;
    options.start = demo.start;
    options.goal = demo.goal;
    options.tau_s = demo.duration_s;
    options.dt_s = std::min(integration_dt_s, 0.5 * maxStableStep_s(spec.k, spec.d, demo.duration_s, Integrator::rk4));
    Eigen::MatrixXd x;
    try {
      x = sampleRollout(spec, options, demo.raw_t_s);
    } catch (const common::InputError& error) {  // it knows the times, not the file they came from
      throw common::InputError({demo.source, 0, 0, "t"}, error.message());
    }
    const Eigen::VectorXd errors = (x - demo.raw_position).colwise().norm();
    DemoFitReport report;
    report.source = demo.source;
    report.samples = static_cast<int>(demo.raw_t_s.size());
    report.duration_s = demo.duration_s;
    report.rmse_m = std::sqrt(errors.squaredNorm() / static_cast<double>(errors.size()));
    report.max_error_m = errors.maxCoeff();
    reports.push_back(report);
  }
  return reports;
}

// A window longer than a demo would be clamped to it without a word: the user asked for a smoothing the
// data cannot give.
void checkSmoothingWindow(const FitOptions& o, const std::vector<Demo>& demos) {
  for (const Demo& demo : demos) {
    const double duration_s = demo.t_s(demo.t_s.size() - 1) - demo.t_s(0);
    if (o.smoothing.window_s > duration_s) {
      std::ostringstream msg;
      msg << "a window of " << o.smoothing.window_s << " s is longer than the demo " << demo.source << " ("
          << duration_s << " s)";
      throw optionError("smoothing_window_s", msg.str());
    }
  }
}

SkillSpec fitSkill(const std::vector<Demo>& demos, const FitOptions& options) {
  checkOptions(options);
  checkDemos(demos);
  checkBasisCount(options, demos);
  checkSmoothingWindow(options, demos);
  std::vector<PreparedDemo> prepared;
  std::vector<std::string> warnings;
  for (const Demo& demo : demos) {
    prepared.push_back(prepareDemo(demo, options.smoothing));
    // A start and goal this close are smoothing residue, not a direction: make them equal so every
    // rollout of the skill takes the documented start == goal fallback instead of a random rotation.
    PreparedDemo& p = prepared.back();
    const double extent = (p.position.colwise() - p.start).colwise().norm().maxCoeff();
    const double gap = (p.goal - p.start).norm();
    if (gap > 0 && gap < kCloseEndsFraction * extent) {
      p.goal = p.start;
      warnings.push_back(demo.source + ": start and goal " + std::to_string(gap) +
                         " m apart (< 0.1 % of the path extent): treated as equal");
    }
  }

  SkillSpec spec;
  spec.variant = options.variant;
  spec.columns = demos.front().columns;
  spec.alpha = options.alpha;
  spec.d = options.d;
  spec.k = options.k > 0 ? options.k : options.d * options.d / 4.0;
  spec.tau_s = prepared.front().duration_s;
  spec.basis = makeBasis(options.basis_count, options.alpha, options.overlap);
  spec.demo_start = prepared.front().start;
  spec.demo_goal = prepared.front().goal;
  spec.weights = Eigen::MatrixXd::Zero(spec.dimension(), options.basis_count);

  spec.fit.warnings = warnings;
  std::vector<Eigen::MatrixXd> transforms;
  for (const PreparedDemo& demo : prepared) {
    auto transform = forcingTransform(spec.variant, spec.demo_start, spec.demo_goal, demo.start, demo.goal);
    for (const auto& w : transform.warnings) spec.fit.warnings.push_back(demo.source + ": " + w);
    transforms.push_back(std::move(transform.matrix));
  }
  const detail::ForcingData data = detail::buildForcingData(spec, prepared, transforms);
  spec.weights = detail::fitLwr(spec, data);
  spec.fit.method = toString(options.method);
  if (options.method != FitMethod::lwr) {
    spec.fit.regularization = options.regularization;
    spec.fit.huber_delta = options.huber_delta;
    spec.fit.solver = detail::fitCeresForcing(data, options.regularization, options.huber_delta,
                                              options.max_iterations, spec.weights);
  }
  if (options.method == FitMethod::ceres_trajectory) {
    spec.fit.huber_delta = 0;
    spec.fit.solver = detail::fitCeresTrajectory(spec, prepared, transforms, options.regularization,
                                                 options.max_iterations, options.integration_dt_s, spec.weights);
  }
  spec.fit.smoothing_window_s = prepared.front().window_s;
  spec.fit.demos = evaluateFit(spec, prepared, options.integration_dt_s);
  return spec;
}

}  // namespace dmp
