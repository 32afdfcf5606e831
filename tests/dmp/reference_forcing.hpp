#pragma once
// Straightforward reference evaluations for the dmp tests, written from the paper's equations and
// nothing else: every basis, std::exp, long double, no windows, no caching.
//   psi_i(s) = exp(-h_i (s - c_i)^2)   (eq. 5, of the phase)     phi_i = psi_i / sum_j psi_j   (eq. 4)
//   M f(s) = s M sum_i phi_i w_i       (eq. 4 with the transform M of eq. 13)
#include <Eigen/Core>
#include <cmath>

#include "dmp/basis.hpp"

namespace dmp_test {

inline Eigen::VectorXd referenceForcing(const dmp::BasisSpec& basis, const Eigen::MatrixXd& weights,
                                        const Eigen::MatrixXd& transform, double s) {
  const int n = basis.size();
  // Shift the exponents by their minimum: the same normalized values, without 0/0 as s -> 0.
  long double min_exponent = INFINITY;
  for (int i = 0; i < n; ++i) {
    const long double delta = static_cast<long double>(s) - basis.centers(i);
    min_exponent = std::min(min_exponent, basis.widths(i) * delta * delta);
  }
  long double sum = 0;
  Eigen::Matrix<long double, Eigen::Dynamic, 1> raw = Eigen::Matrix<long double, Eigen::Dynamic, 1>::Zero(weights.rows());
  for (int i = 0; i < n; ++i) {
    const long double delta = static_cast<long double>(s) - basis.centers(i);
    const long double psi = std::exp(min_exponent - basis.widths(i) * delta * delta);
    sum += psi;
    for (Eigen::Index r = 0; r < weights.rows(); ++r) raw(r) += psi * weights(r, i);
  }
  raw /= sum;
  return (transform.cast<long double>() * raw * static_cast<long double>(s)).cast<double>();
}

/// The forcing's magnitude scale at phase s: s max_i |M w_i| (errors are measured relative to it).
inline double forcingScale(const Eigen::MatrixXd& weights, const Eigen::MatrixXd& transform, double s) {
  return s * (transform * weights).colwise().norm().maxCoeff();
}

}  // namespace dmp_test
