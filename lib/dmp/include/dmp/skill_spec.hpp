#pragma once
// The static description of a learned skill: everything a rollout needs, nothing that changes while
// it runs (that is dmp::Rollout). Read from and written to skill files (dmp/skill_file.hpp).
#include <Eigen/Core>
#include <string>
#include <vector>

#include "dmp/basis.hpp"
#include "dmp/variant.hpp"

namespace dmp {

/// How well the fitted skill reproduces one demonstration (rollout with that demo's start, goal and
/// duration, compared with the demo's raw samples).
struct DemoFitReport {
  std::string source;  ///< file name (or "" for in-memory demos)
  int samples = 0;
  double duration_s = 0;
  double rmse_m = 0;       ///< root mean square position error over samples (Euclidean norm)
  double max_error_m = 0;  ///< largest Euclidean position error
};

/// The essentials of a ceres::Solver::Summary (empty for the closed-form `lwr` method).
struct SolverReport {
  std::string termination;  ///< "CONVERGENCE", "NO_CONVERGENCE", ... ("" if no solver ran)
  int iterations = 0;
  double initial_cost = 0, final_cost = 0;
  double time_s = 0;
  int parameters = 0, residuals = 0;
  std::string linear_solver;
};

struct FitReport {
  std::string method;             ///< a FitMethod name: "lwr" | "ceres" | "ceres_trajectory"
  double regularization = 0;      ///< Tikhonov weight lambda
  double huber_delta = 0;         ///< 0 = plain least squares
  double smoothing_window_s = 0;  ///< Savitzky-Golay window used on the demos
  std::vector<DemoFitReport> demos;
  SolverReport solver;
  std::vector<std::string> warnings;  ///< fallbacks taken while fitting (start == goal, ...)
};

struct SkillSpec {
  Variant variant = Variant::modified;
  std::vector<std::string> columns;  ///< dimension names, e.g. {"x","y","z"}; size() is the dimension
  double alpha = 4.0;                ///< phase decay, tau ds/dt = -alpha s
  double k = 156.25;                 ///< spring, 1/s^2 in normalized time
  double d = 25.0;                   ///< damping
  double tau_s = 1.0;                ///< duration of the reference demo
  BasisSpec basis;
  /// D x N: column i holds basis i's weight in every dimension. Units: metres (forcing in the
  /// reference demo's frame, before the variant's transform).
  Eigen::MatrixXd weights;
  Eigen::VectorXd demo_start, demo_goal;  ///< reference (first) demo, after smoothing
  FitReport fit;

  int dimension() const { return static_cast<int>(columns.size()); }
};

/// Throws std::invalid_argument naming the first inconsistent field (sizes, signs, NaN).
void checkSkill(const SkillSpec& spec);

}  // namespace dmp
