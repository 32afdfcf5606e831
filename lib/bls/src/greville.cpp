#include "bls/greville.hpp"

#include <Eigen/QR>
#include <algorithm>
#include <stdexcept>

namespace bls {

GrevilleState::GrevilleState(const Eigen::MatrixXd& A, const Eigen::MatrixXd& A_pinv) {
  if (A_pinv.rows() != A.cols() || A_pinv.cols() != A.rows())
    throw std::invalid_argument("GrevilleState: A+ must be k x N for A N x k");
  rows_ = A.rows();
  const Eigen::Index capacity = std::max<Eigen::Index>(16, 2 * rows_);
  a_t_.setZero(A.cols(), capacity);
  pinv_.setZero(A.cols(), capacity);
  a_t_.leftCols(rows_) = A.transpose();
  pinv_.leftCols(rows_) = A_pinv;
}

void GrevilleState::reserveRows(Eigen::Index needed) {
  if (needed <= a_t_.cols()) return;
  const Eigen::Index capacity = std::max(needed, 2 * a_t_.cols());
  a_t_.conservativeResize(Eigen::NoChange, capacity);
  pinv_.conservativeResize(Eigen::NoChange, capacity);
}

bool GrevilleState::appendRow(const Eigen::Ref<const Eigen::VectorXd>& a,
                              const Eigen::Ref<const Eigen::RowVectorXd>& y, Eigen::MatrixXd& W, double tol) {
  const Eigen::Index k = cols();
  if (a.size() != k || W.rows() != k || y.size() != W.cols())
    throw std::invalid_argument("GrevilleState::appendRow: shape mismatch");
  reserveRows(rows_ + 1);
  const auto At = a_t_.leftCols(rows_);
  auto Ap = pinv_.leftCols(rows_);
  d_.noalias() = Ap.transpose() * a;  // d^T = a A+            (eq. 17)
  c_ = a;
  c_.noalias() -= At * d_;            // c = a - d^T A         (eq. 18)
  if (c_.squaredNorm() < 0.25 * a.squaredNorm() && rows_ > 0) {
    // Heavy cancellation leaves c with rounding components inside the row space of A, which the c+ branch
    // would amplify by 1/|c|. One re-projection ("twice is enough", as in Gram-Schmidt) removes them; in
    // exact arithmetic it changes nothing (c A+ = 0).
    e_.noalias() = Ap.transpose() * c_;
    d_ += e_;
    c_.noalias() -= At * e_;
  }
  const double c_norm2 = c_.squaredNorm();
  const bool new_direction = c_norm2 > tol * tol * a.squaredNorm();
  if (new_direction) {
    b_ = c_ / c_norm2;                // b = c+                (eq. 19, c != 0)
  } else {
    b_.noalias() = Ap * d_;           // b = A+ d (1 + d^T d)^-1   (eq. 19, c = 0)
    b_ /= 1.0 + d_.squaredNorm();
  }
  Ap.noalias() -= b_ * d_.transpose();
  pinv_.col(rows_) = b_;
  a_t_.col(rows_) = a;
  ++rows_;
  // W' = W + b (y - a W)   (eq. 20)
  const Eigen::RowVectorXd residual = y - a.transpose() * W;
  W.noalias() += b_ * residual;
  return new_direction;
}

bool GrevilleState::appendColumn(const Eigen::Ref<const Eigen::VectorXd>& h, const Eigen::MatrixXd& Y,
                                 Eigen::MatrixXd& W, double tol) {
  const Eigen::Index k = cols();
  if (h.size() != rows_ || Y.rows() != rows_ || W.rows() != k || W.cols() != Y.cols())
    throw std::invalid_argument("GrevilleState::appendColumn: shape mismatch");
  const auto At = a_t_.leftCols(rows_);
  const auto Ap = pinv_.leftCols(rows_);
  Eigen::VectorXd d = Ap * h;                  // d = A+ h
  Eigen::VectorXd c = h - At.transpose() * d;  // c = h - A d: the part of h outside the column space of A
  if (c.squaredNorm() < 0.25 * h.squaredNorm() && k > 0) {  // re-project once, as in appendRow
    const Eigen::VectorXd e = Ap * c;
    d += e;
    c.noalias() -= At.transpose() * e;
  }
  const double c_norm2 = c.squaredNorm();
  const bool new_direction = c_norm2 > tol * tol * h.squaredNorm();
  Eigen::RowVectorXd b;                        // b^T (1 x N)
  if (new_direction) {
    b = c.transpose() / c_norm2;
  } else {
    b = d.transpose() * Ap / (1.0 + d.squaredNorm());
  }
  const Eigen::RowVectorXd bY = b * Y;         // weights of the new node
  // Grow by one row of A^T and A+ (k -> k + 1); the column layout (sample per column) is kept.
  Eigen::MatrixXd new_at(k + 1, a_t_.cols());
  Eigen::MatrixXd new_pinv(k + 1, pinv_.cols());
  new_at.topRows(k) = a_t_;
  new_at.row(k).setZero();
  new_at.row(k).head(rows_) = h.transpose();
  new_pinv.topRows(k) = pinv_;
  new_pinv.topLeftCorner(k, rows_).noalias() -= d * b;  // A+ - d b^T
  new_pinv.row(k).setZero();
  new_pinv.row(k).head(rows_) = b;
  a_t_.swap(new_at);
  pinv_.swap(new_pinv);
  W.noalias() -= d * bY;                       // W - d b^T Y
  W.conservativeResize(k + 1, Eigen::NoChange);
  W.row(k) = bY;
  d_.resize(0);
  return new_direction;
}

Eigen::MatrixXd pseudoInverse(const Eigen::MatrixXd& A, double tol) {
  if (A.size() == 0) return Eigen::MatrixXd::Zero(A.cols(), A.rows());
  Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod;
  cod.setThreshold(tol);
  cod.compute(A);
  return cod.pseudoInverse();
}

}  // namespace bls
