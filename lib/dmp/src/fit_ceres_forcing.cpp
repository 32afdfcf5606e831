// Ceres least squares of the forcing term over all samples of all demos.
#include <ceres/ceres.h>

#include <cmath>

#include "forcing_samples.hpp"
#include "solver_report.hpp"

namespace dmp::detail {
namespace {

// Residuals of consecutive samples of one demo that share a basis window (one cell of the basis):
// r_t = f_t - M s_t sum_j phi_tj w_{first+j}, with one parameter block per active weight column.
// Grouping by cell keeps the number of residual blocks near N, not n (autodiff overhead is per block).
struct ForcingResidual {
  ForcingResidual(const ForcingData& data, std::vector<int> samples) : data_(data), samples_(std::move(samples)) {}
  template <typename T>
  bool operator()(T const* const* w, T* residual) const {
    const Eigen::Index D = data_.dimension;
    T raw[16];  // D <= 16, checked by the caller
    for (std::size_t i = 0; i < samples_.size(); ++i) {
      const ForcingSample& sample = data_.samples[samples_[i]];
      const double* phi = data_.phi.data() + sample.phi_offset;
      const Eigen::MatrixXd& M = data_.transforms[sample.demo];
      for (Eigen::Index r = 0; r < D; ++r) {
        raw[r] = T(0.0);
        for (int j = 0; j < sample.window.count; ++j) raw[r] += phi[j] * w[j][r];
        raw[r] *= sample.s;
      }
      for (Eigen::Index r = 0; r < D; ++r) {
        T model = T(0.0);
        for (Eigen::Index c = 0; c < D; ++c) model += M(r, c) * raw[c];
        residual[i * D + r] = data_.targets(r, samples_[i]) - model;
      }
    }
    return true;
  }
  const ForcingData& data_;
  std::vector<int> samples_;
};

}  // namespace

SolverReport fitCeresForcing(const ForcingData& data, double regularization, double huber_delta, int max_iterations,
                             Eigen::MatrixXd& weights) {
  const int D = data.dimension;
  if (D > 16) throw std::invalid_argument("the ceres fit supports at most 16 dimensions");
  ceres::Problem::Options problem_options;
  problem_options.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  ceres::Problem problem(problem_options);
  ceres::HuberLoss huber(huber_delta > 0 ? huber_delta : 1.0);
  ceres::LossFunction* loss = huber_delta > 0 ? &huber : nullptr;
  std::vector<double*> blocks;
  const auto n = static_cast<int>(data.samples.size());
  for (int begin = 0; begin < n;) {
    const ForcingSample& head = data.samples[begin];
    std::vector<int> group;
    int end = begin;
    // A robust loss acts on a whole block's squared norm, so with Huber every sample is its own block.
    for (; end < n && !(loss != nullptr && end > begin); ++end) {
      const ForcingSample& sample = data.samples[end];
      if (sample.demo != head.demo || sample.window.first != head.window.first ||
          sample.window.count != head.window.count)
        break;
      group.push_back(end);
    }
    auto* cost = new ceres::DynamicAutoDiffCostFunction<ForcingResidual, 8>(new ForcingResidual(data, group));
    blocks.clear();
    for (int j = 0; j < head.window.count; ++j) {
      cost->AddParameterBlock(D);
      blocks.push_back(weights.col(head.window.first + j).data());
    }
    cost->SetNumResiduals(D * static_cast<int>(group.size()));
    problem.AddResidualBlock(cost, loss, blocks);
    begin = end;
  }
  const double factor = std::sqrt(regularization * static_cast<double>(data.samples.size()));
  for (Eigen::Index l = 0; l < weights.cols(); ++l) {
    if (regularization <= 0) break;
    auto* cost = new ceres::DynamicAutoDiffCostFunction<RidgeResidual, 4>(
        new RidgeResidual(Eigen::VectorXd::Zero(D), factor));
    cost->AddParameterBlock(D);
    cost->SetNumResiduals(D);
    problem.AddResidualBlock(cost, nullptr, weights.col(l).data());
  }
  // D N parameters (~100): dense normal equations beat sparse factorization at this size.
  const auto solver = ceres::DENSE_NORMAL_CHOLESKY;
  ceres::Solver::Summary summary;
  ceres::Solve(solverOptions(max_iterations, solver), &problem, &summary);
  return toSolverReport(summary);
}

}  // namespace dmp::detail
