#include "bls/recursive_ridge.hpp"

#include <Eigen/Cholesky>
#include <Eigen/QR>
#include <stdexcept>

namespace bls {

RecursiveRidge::RecursiveRidge(Eigen::MatrixXd P) : p_(std::move(P)) {
  if (p_.rows() != p_.cols()) throw std::invalid_argument("RecursiveRidge: P must be square");
  u_.resize(p_.rows());
}

Eigen::MatrixXd RecursiveRidge::inverseGram() const {
  Eigen::MatrixXd full = p_.selfadjointView<Eigen::Lower>();
  return full;
}

void RecursiveRidge::appendRow(const Eigen::Ref<const Eigen::VectorXd>& a,
                               const Eigen::Ref<const Eigen::RowVectorXd>& y, Eigen::MatrixXd& W) {
  const Eigen::Index k = size();
  if (a.size() != k || W.rows() != k || y.size() != W.cols())
    throw std::invalid_argument("RecursiveRidge::appendRow: shape mismatch");
  u_.noalias() = p_.selfadjointView<Eigen::Lower>() * a;  // u = P a
  const double s = 1.0 + a.dot(u_);                        // s = 1 + a^T P a >= 1
  // W' = W + u (y - a^T W) / s, then P' = P - u u^T / s. One output at a time keeps this allocation-free.
  for (Eigen::Index j = 0; j < W.cols(); ++j) {
    const double r = (y(j) - a.dot(W.col(j))) / s;
    W.col(j).noalias() += r * u_;
  }
  p_.selfadjointView<Eigen::Lower>().rankUpdate(u_, -1.0 / s);
}

void RecursiveRidge::appendRows(const Eigen::MatrixXd& Ax, const Eigen::MatrixXd& Yx, Eigen::MatrixXd& W) {
  const Eigen::Index k = size();
  if (Ax.cols() != k || Yx.rows() != Ax.rows() || W.rows() != k || Yx.cols() != W.cols())
    throw std::invalid_argument("RecursiveRidge::appendRows: shape mismatch");
  if (Ax.rows() == 0) return;
  if (Ax.rows() == 1) return appendRow(Ax.row(0).transpose(), Yx.row(0), W);
  const Eigen::MatrixXd U = p_.selfadjointView<Eigen::Lower>() * Ax.transpose();  // k x r
  Eigen::MatrixXd S = Ax * U;                                                      // r x r
  S.diagonal().array() += 1.0;
  const Eigen::LLT<Eigen::MatrixXd> llt(S);
  if (llt.info() != Eigen::Success) throw std::runtime_error("RecursiveRidge: I + A_x P A_x^T not positive definite");
  const Eigen::MatrixXd residual = Yx - Ax * W;
  W.noalias() += U * llt.solve(residual);
  // P - U S^-1 U^T = P - M M^T with M = U L^-T.
  const Eigen::MatrixXd M = llt.matrixL().solve(U.transpose()).transpose();
  p_.selfadjointView<Eigen::Lower>().rankUpdate(M, -1.0);
}

void RecursiveRidge::appendColumns(const Eigen::MatrixXd& A, const Eigen::MatrixXd& H, const Eigen::MatrixXd& Y,
                                   double lambda, Eigen::MatrixXd& W) {
  const Eigen::Index k = size();
  const Eigen::Index m = H.cols();
  if (A.cols() != k || H.rows() != A.rows() || Y.rows() != A.rows() || W.rows() != k || W.cols() != Y.cols())
    throw std::invalid_argument("RecursiveRidge::appendColumns: shape mismatch");
  if (m == 0) return;
  const Eigen::MatrixXd G = p_.selfadjointView<Eigen::Lower>() * (A.transpose() * H);  // k x m: ridge fit of H on A
  // The Schur complement H^T H + lambda I - H^T A G, written as a sum of positive semidefinite terms:
  // with R = H - A G and A^T A G = A^T H - lambda G, H^T H - H^T A G = R^T R + lambda G^T G. The direct form
  // cancels ~|H|^2 down to ~|R|^2 when new nodes are nearly in the span of the old (tanh at small shrink).
  const Eigen::MatrixXd R = H - A * G;
  Eigen::MatrixXd Sh(m, m);
  Sh.setZero();
  Sh.selfadjointView<Eigen::Lower>().rankUpdate(R.transpose());
  Sh.selfadjointView<Eigen::Lower>().rankUpdate(G.transpose(), lambda);
  Sh.diagonal().array() += lambda;
  const Eigen::LLT<Eigen::MatrixXd> llt(Sh);
  if (llt.info() != Eigen::Success) throw std::runtime_error("RecursiveRidge: Schur complement not positive definite");
  const Eigen::MatrixXd Wh = llt.solve(H.transpose() * (Y - A * W));    // m x q
  const Eigen::MatrixXd ShInv = llt.solve(Eigen::MatrixXd::Identity(m, m));
  const Eigen::MatrixXd GS = G * ShInv;                                 // k x m
  Eigen::MatrixXd P(k + m, k + m);
  P.topLeftCorner(k, k) = p_.selfadjointView<Eigen::Lower>();
  P.topLeftCorner(k, k).noalias() += GS * G.transpose();
  P.bottomLeftCorner(m, k) = -GS.transpose();
  P.topRightCorner(k, m) = -GS;
  P.bottomRightCorner(m, m) = ShInv;
  p_.swap(P);
  u_.resize(k + m);
  W.noalias() -= G * Wh;
  W.conservativeResize(k + m, Eigen::NoChange);
  W.bottomRows(m) = Wh;
}

Eigen::MatrixXd ridgeSolve(const Eigen::MatrixXd& A, const Eigen::MatrixXd& Y, double lambda, double tol) {
  if (!(lambda > 0.0)) {
    Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod;
    cod.setThreshold(tol);
    cod.compute(A);
    return cod.solve(Y);
  }
  if (A.rows() >= A.cols()) {
    Eigen::MatrixXd gram(A.cols(), A.cols());
    gram.setZero();
    gram.selfadjointView<Eigen::Lower>().rankUpdate(A.transpose());
    gram.diagonal().array() += lambda;
    const Eigen::LDLT<Eigen::MatrixXd> ldlt(gram);
    return ldlt.solve(A.transpose() * Y);
  }
  // Wide: W = A^T (A A^T + lambda I)^-1 Y, the same minimizer through an N x N system.
  Eigen::MatrixXd gram(A.rows(), A.rows());
  gram.setZero();
  gram.selfadjointView<Eigen::Lower>().rankUpdate(A);
  gram.diagonal().array() += lambda;
  const Eigen::LDLT<Eigen::MatrixXd> ldlt(gram);
  return A.transpose() * ldlt.solve(Y);
}

Eigen::MatrixXd ridgeInverseGram(const Eigen::MatrixXd& A, double lambda) {
  const Eigen::Index k = A.cols();
  Eigen::MatrixXd gram(k, k);
  gram.setZero();
  gram.selfadjointView<Eigen::Lower>().rankUpdate(A.transpose());
  gram.diagonal().array() += lambda;
  const Eigen::LLT<Eigen::MatrixXd> llt(gram);  // reads the lower triangle only
  Eigen::MatrixXd P = llt.solve(Eigen::MatrixXd::Identity(k, k));
  return 0.5 * (P + P.transpose());
}

}  // namespace bls
