#pragma once
#include <ceres/ceres.h>

#include "dmp/skill_spec.hpp"

namespace dmp::detail {

inline SolverReport toSolverReport(const ceres::Solver::Summary& summary) {
  SolverReport report;
  report.termination = ceres::TerminationTypeToString(summary.termination_type);
  report.iterations = summary.num_successful_steps + summary.num_unsuccessful_steps;
  report.initial_cost = summary.initial_cost;
  report.final_cost = summary.final_cost;
  report.time_s = summary.total_time_in_seconds;
  report.parameters = summary.num_parameters;
  report.residuals = summary.num_residuals;
  report.linear_solver = ceres::LinearSolverTypeToString(summary.linear_solver_type_used);
  return report;
}

/// Options shared by both fits: the problems are linear least squares (up to the Huber loss), so a huge
/// initial trust region makes the first step the Gauss-Newton solution.
inline ceres::Solver::Options solverOptions(int max_iterations, ceres::LinearSolverType solver) {
  ceres::Solver::Options options;
  options.linear_solver_type = solver;
  options.max_num_iterations = max_iterations;
  options.initial_trust_region_radius = 1e12;
  options.max_trust_region_radius = 1e16;
  options.function_tolerance = 1e-12;
  options.gradient_tolerance = 1e-14;
  options.parameter_tolerance = 1e-12;
  options.num_threads = 1;  // deterministic, and the machine is shared
  options.logging_type = ceres::SILENT;
  options.minimizer_progress_to_stdout = false;
  return options;
}

/// Tikhonov residual sqrt(lambda) (w - w0) / scale on one weight column.
struct RidgeResidual {
  RidgeResidual(Eigen::VectorXd prior, double sqrt_lambda_over_scale)
      : prior_(std::move(prior)), factor_(sqrt_lambda_over_scale) {}
  template <typename T>
  bool operator()(T const* const* w, T* residual) const {
    for (Eigen::Index r = 0; r < prior_.size(); ++r) residual[r] = factor_ * (w[0][r] - prior_[r]);
    return true;
  }
  Eigen::VectorXd prior_;
  double factor_;
};

}  // namespace dmp::detail
