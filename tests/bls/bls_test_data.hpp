#pragma once
// Seeded test data for the bls tests: well-conditioned random matrices and a known nonlinear 6 -> 2 map
// with wrench-like inputs (forces ~20 N, torques ~2 N·m) and noisy targets.
#include <Eigen/Dense>
#include <cmath>

#include "common/random.hpp"

namespace bls_test {

inline Eigen::MatrixXd gaussian(Eigen::Index rows, Eigen::Index cols, common::Random& rng) {
  Eigen::MatrixXd M(rows, cols);
  for (Eigen::Index j = 0; j < cols; ++j)
    for (Eigen::Index i = 0; i < rows; ++i) M(i, j) = rng.normal(0.0, 1.0);
  return M;
}

struct Dataset {
  Eigen::MatrixXd X;  ///< N x 6
  Eigen::MatrixXd Y;  ///< N x 2
};

/// y1 = sin(2 u1) + 0.5 u2 u3,  y2 = tanh(u4 - u5) + 0.3 u6^2,  u ~ U[-1, 1]^6,
/// x = (20 u1, 20 u2, 20 u3, 2 u4, 2 u5, 2 u6), targets plus N(0, noise^2).
inline Dataset nonlinearMap(Eigen::Index n, double noise, common::Random& rng) {
  Dataset d{Eigen::MatrixXd(n, 6), Eigen::MatrixXd(n, 2)};
  for (Eigen::Index i = 0; i < n; ++i) {
    double v[6];
    for (double& x : v) x = rng.uniform(-1.0, 1.0);
    d.Y(i, 0) = std::sin(2.0 * v[0]) + 0.5 * v[1] * v[2] + noise * rng.normal(0.0, 1.0);
    d.Y(i, 1) = std::tanh(v[3] - v[4]) + 0.3 * v[5] * v[5] + noise * rng.normal(0.0, 1.0);
    for (int j = 0; j < 3; ++j) {
      d.X(i, j) = 20.0 * v[j];
      d.X(i, j + 3) = 2.0 * v[j + 3];
    }
  }
  return d;
}

/// RMSE per output divided by that output's standard deviation, averaged over outputs (0 = perfect,
/// 1 = no better than predicting the mean).
inline double normalizedRmse(const Eigen::MatrixXd& prediction, const Eigen::MatrixXd& truth) {
  const Eigen::RowVectorXd mean = truth.colwise().mean();
  const Eigen::ArrayXXd err2 = (prediction - truth).array().square();
  const Eigen::ArrayXXd var = (truth.rowwise() - mean).array().square();
  return std::sqrt((err2.colwise().mean() / var.colwise().mean()).mean());
}

inline double relativeError(const Eigen::MatrixXd& a, const Eigen::MatrixXd& reference) {
  return (a - reference).norm() / reference.norm();
}

}  // namespace bls_test
