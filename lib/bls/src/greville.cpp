#include "bls/greville.hpp"

#include <Eigen/QR>
#include <stdexcept>

namespace bls {

GrevilleState::GrevilleState(Eigen::Index k) {
  p_.setZero(k, k);
  g_.setZero(k, k);
}

GrevilleState::GrevilleState(Eigen::MatrixXd P, Eigen::MatrixXd G) : p_(std::move(P)), g_(std::move(G)) {
  if (p_.rows() != p_.cols() || g_.rows() != p_.rows() || g_.cols() != p_.cols())
    throw std::invalid_argument("GrevilleState: P and G must both be k x k");
}

GrevilleState GrevilleState::fromPseudoInverse(const Eigen::MatrixXd& A, const Eigen::MatrixXd& A_pinv) {
  if (A_pinv.rows() != A.cols() || A_pinv.cols() != A.rows())
    throw std::invalid_argument("GrevilleState: A+ must be k x N for A N x k");
  GrevilleState s(A.cols());
  s.p_.noalias() = A_pinv * A;
  s.g_.selfadjointView<Eigen::Lower>().rankUpdate(A_pinv);
  return s;
}

Eigen::MatrixXd GrevilleState::pinvTimesA() const { return p_; }

Eigen::MatrixXd GrevilleState::pinvGram() const {
  Eigen::MatrixXd full = g_.selfadjointView<Eigen::Lower>();
  return full;
}

bool GrevilleState::appendRow(const Eigen::Ref<const Eigen::VectorXd>& a,
                              const Eigen::Ref<const Eigen::RowVectorXd>& y, Eigen::MatrixXd& W, double tol) {
  const Eigen::Index k = cols();
  if (a.size() != k || W.rows() != k || y.size() != W.cols())
    throw std::invalid_argument("GrevilleState::appendRow: shape mismatch");
  const auto G = g_.selfadjointView<Eigen::Lower>();
  c_ = a;
  c_.noalias() -= p_.transpose() * a;  // c = a - a P = a - d^T A        (eq. 18)
  a_d_ = a;                            // the row whose a A+ is d^T
  if (c_.squaredNorm() < 0.25 * a.squaredNorm()) {
    // Heavy cancellation leaves c with rounding components inside the row space, which the c+ branch would
    // amplify by 1/|c|. One re-projection ("twice is enough", as in Gram-Schmidt) removes them: d += A+^T c,
    // c -= c P. In exact arithmetic it changes nothing (c A+ = 0).
    a_d_ += c_;
    e_.noalias() = p_.transpose() * c_;
    c_ -= e_;
  }
  ga_.noalias() = G * a_d_;               // A+ d = G (a_d)^T
  const double s = 1.0 + a_d_.dot(ga_);   // 1 + d^T d
  const double c_norm2 = c_.squaredNorm();
  const bool new_direction = c_norm2 > tol * tol * a.squaredNorm();
  if (new_direction) {
    b_ = c_ / c_norm2;                    // b = c+                      (eq. 19, c != 0)
  } else {
    b_ = ga_ / s;                         // b = A+ d / (1 + d^T d)      (eq. 19, c = 0)
  }
  // W' = W + b (y - a W)   (eq. 20)
  residual_.noalias() = a.transpose() * W;
  residual_ = y - residual_;
  W.noalias() += b_ * residual_;
  // A'+ = [A+ - b d^T | b] gives G' = G - b g^T - g b^T + s b b^T (g = A+ d) and A'+ A' = P + b c.
  if (new_direction) {
    g_.selfadjointView<Eigen::Lower>().rankUpdate(b_, ga_, -1.0);
    g_.selfadjointView<Eigen::Lower>().rankUpdate(b_, s);
  } else {
    g_.selfadjointView<Eigen::Lower>().rankUpdate(ga_, -1.0 / s);  // the same with b = g / s
  }
  p_.noalias() += b_ * c_.transpose();
  return new_direction;
}

bool appendColumn(Eigen::MatrixXd& A, Eigen::MatrixXd& A_pinv, const Eigen::Ref<const Eigen::VectorXd>& h,
                  const Eigen::MatrixXd& Y, Eigen::MatrixXd& W, double tol) {
  const Eigen::Index n = A.rows(), k = A.cols();
  if (A_pinv.rows() != k || A_pinv.cols() != n || h.size() != n || Y.rows() != n || W.rows() != k ||
      W.cols() != Y.cols())
    throw std::invalid_argument("bls::appendColumn: shape mismatch");
  Eigen::VectorXd d = A_pinv * h;   // d = A+ h
  Eigen::VectorXd c = h - A * d;    // c = h - A d: the part of h outside the column space of A
  if (c.squaredNorm() < 0.25 * h.squaredNorm() && k > 0) {  // re-project once, as in appendRow
    const Eigen::VectorXd e = A_pinv * c;
    d += e;
    c.noalias() -= A * e;
  }
  const double c_norm2 = c.squaredNorm();
  const bool new_direction = c_norm2 > tol * tol * h.squaredNorm();
  Eigen::RowVectorXd b;             // b^T (1 x N)
  if (new_direction) {
    b = c.transpose() / c_norm2;
  } else {
    b = d.transpose() * A_pinv / (1.0 + d.squaredNorm());
  }
  const Eigen::RowVectorXd bY = b * Y;  // weights of the new node
  A_pinv.noalias() -= d * b;            // A+ - d b^T
  A_pinv.conservativeResize(k + 1, Eigen::NoChange);
  A_pinv.row(k) = b;
  A.conservativeResize(Eigen::NoChange, k + 1);
  A.col(k) = h;
  W.noalias() -= d * bY;                // W - d b^T Y
  W.conservativeResize(k + 1, Eigen::NoChange);
  W.row(k) = bY;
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
