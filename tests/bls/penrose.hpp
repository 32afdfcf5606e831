#pragma once
// The four Penrose conditions, as relative residuals: X is the Moore-Penrose inverse of A iff all are ~0.
#include <Eigen/Dense>
#include <algorithm>

namespace bls_test {

/// max of |AXA - A|/|A|, |XAX - X|/|X|, |(AX)^T - AX|/|AX|, |(XA)^T - XA|/|XA| (Frobenius norms).
inline double penroseResidual(const Eigen::MatrixXd& A, const Eigen::MatrixXd& X) {
  const Eigen::MatrixXd AX = A * X, XA = X * A;
  const auto rel = [](const Eigen::MatrixXd& r, const Eigen::MatrixXd& ref) {
    return r.norm() / std::max(ref.norm(), 1e-300);
  };
  return std::max({rel(AX * A - A, A), rel(XA * X - X, X), rel(AX.transpose() - AX, AX),
                   rel(XA.transpose() - XA, XA)});
}

}  // namespace bls_test
