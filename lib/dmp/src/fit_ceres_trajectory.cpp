// Ceres least squares of the rollout's positions against the raw demo samples, differentiating
// (ceres::Jet) through the same RK4 step that dmp::Rollout uses.
#include <ceres/ceres.h>

#include <cmath>

#include "dmp/forcing_transform.hpp"
#include "forcing_samples.hpp"
#include "integration.hpp"
#include "solver_report.hpp"

namespace dmp::detail {
namespace {

// The forcing evaluation points of one demo's rollout, fixed before the solve: RK4 needs f at the
// start (= the previous end), middle and end of every substep.
struct Schedule {
  struct Point { double s; BasisWindow window; int phi_offset; };
  std::vector<Point> points;        // 0: t = 0, then (mid, end) per substep
  std::vector<double> phi;
  std::vector<double> h;            // normalized step per substep
  std::vector<int> sample_after;    // per substep: index of the demo sample it ends on, or -1
};

Schedule makeSchedule(const SkillSpec& spec, const PreparedDemo& demo, double max_dt_s) {
  Schedule schedule;
  const BasisEvaluator basis(spec.basis);
  std::vector<double> phi(basis.maxWindow());
  const double tau = demo.duration_s;
  auto add = [&](double t) {
    Schedule::Point point;
    point.s = std::exp(-spec.alpha * t / tau);
    point.window = basis.evaluate(point.s, phi.data());
    point.phi_offset = static_cast<int>(schedule.phi.size());
    schedule.phi.insert(schedule.phi.end(), phi.begin(), phi.begin() + point.window.count);
    schedule.points.push_back(point);
  };
  add(0.0);
  double t = 0;
  for (Eigen::Index i = 1; i < demo.raw_t_s.size(); ++i) {
    const double span = demo.raw_t_s(i) - t;
    const auto steps = static_cast<int>(std::ceil(span / max_dt_s - 1e-9));
    const double dt = span / steps;
    for (int j = 0; j < steps; ++j) {
      add(t + 0.5 * dt);
      add(t + dt);
      t += dt;
      schedule.h.push_back(dt / tau);
      schedule.sample_after.push_back(j + 1 == steps ? static_cast<int>(i) : -1);
    }
    t = demo.raw_t_s(i);
  }
  return schedule;
}

struct TrajectoryResidual {
  TrajectoryResidual(const SkillSpec& spec, const PreparedDemo& demo, const Eigen::MatrixXd& M, Schedule schedule)
      : spec_(spec), demo_(demo), M_(M), schedule_(std::move(schedule)) {}

  template <typename T>
  void forcing(const Schedule::Point& point, T const* const* w, std::vector<T>& raw, T* out) const {
    const Eigen::Index D = M_.rows();
    const double* phi = schedule_.phi.data() + point.phi_offset;
    for (Eigen::Index r = 0; r < D; ++r) {
      raw[r] = T(0.0);
      for (int j = 0; j < point.window.count; ++j) raw[r] += phi[j] * w[point.window.first + j][r];
      raw[r] *= point.s;
    }
    for (Eigen::Index r = 0; r < D; ++r) {
      out[r] = T(0.0);
      for (Eigen::Index c = 0; c < D; ++c) out[r] += M_(r, c) * raw[c];
    }
  }

  template <typename T>
  bool operator()(T const* const* w, T* residual) const {
    const Eigen::Index D = M_.rows();
    std::vector<T> x(D), v(D, T(0.0)), f0(D), f1(D), f2(D), raw(D);
    for (Eigen::Index r = 0; r < D; ++r) {
      x[r] = T(demo_.start(r));
      residual[r] = x[r] - demo_.raw_position(r, 0);
    }
    forcing(schedule_.points[0], w, raw, f0.data());
    for (std::size_t step = 0; step < schedule_.h.size(); ++step) {
      forcing(schedule_.points[1 + 2 * step], w, raw, f1.data());
      forcing(schedule_.points[2 + 2 * step], w, raw, f2.data());
      for (Eigen::Index r = 0; r < D; ++r)
        rk4Step(x[r], v[r], demo_.goal(r), f0[r], f1[r], f2[r], spec_.k, spec_.d, schedule_.h[step]);
      std::swap(f0, f2);
      if (const int sample = schedule_.sample_after[step]; sample >= 0)
        for (Eigen::Index r = 0; r < D; ++r) residual[sample * D + r] = x[r] - demo_.raw_position(r, sample);
    }
    return true;
  }

  const SkillSpec& spec_;
  const PreparedDemo& demo_;
  const Eigen::MatrixXd& M_;
  Schedule schedule_;
};

}  // namespace

SolverReport fitCeresTrajectory(const SkillSpec& spec, const std::vector<PreparedDemo>& demos,
                                const std::vector<Eigen::MatrixXd>& transforms, double regularization,
                                int max_iterations, double integration_dt_s, Eigen::MatrixXd& weights) {
  const int D = spec.dimension(), N = spec.basis.size();
  ceres::Problem problem;
  std::vector<double*> blocks;
  for (int l = 0; l < N; ++l) blocks.push_back(weights.col(l).data());
  int samples = 0;
  for (std::size_t i = 0; i < demos.size(); ++i) {
    auto* cost = new ceres::DynamicAutoDiffCostFunction<TrajectoryResidual, 16>(new TrajectoryResidual(
        spec, demos[i], transforms[i], makeSchedule(spec, demos[i], integration_dt_s)));
    for (int l = 0; l < N; ++l) cost->AddParameterBlock(D);
    cost->SetNumResiduals(D * static_cast<int>(demos[i].raw_t_s.size()));
    problem.AddResidualBlock(cost, nullptr, blocks);
    samples += static_cast<int>(demos[i].raw_t_s.size());
  }
  if (regularization > 0) {
    // Pull towards the forcing fit, in position units (w / k is the static offset a weight causes):
    // keeps late, weakly observable bases (tiny s) determined.
    const double factor = std::sqrt(regularization * samples) / spec.k;
    for (int l = 0; l < N; ++l) {
      auto* cost = new ceres::DynamicAutoDiffCostFunction<RidgeResidual, 4>(new RidgeResidual(weights.col(l), factor));
      cost->AddParameterBlock(D);
      cost->SetNumResiduals(D);
      problem.AddResidualBlock(cost, nullptr, blocks[l]);
    }
  }
  ceres::Solver::Summary summary;
  ceres::Solve(solverOptions(max_iterations, ceres::DENSE_QR), &problem, &summary);
  return toSolverReport(summary);
}

}  // namespace dmp::detail
