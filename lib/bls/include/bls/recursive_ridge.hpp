#pragma once
// Exact recursive ridge regression (block recursive least squares). With M = A^T A + lambda I and
// P = M^-1, appending rows A_x (r x k) with targets Y_x (r x q) gives, by the Woodbury identity,
//   U  = P A_x^T                      (k x r)
//   S  = I_r + A_x U = L L^T          (r x r, SPD; Cholesky)
//   P' = P - U S^-1 U^T               (kept symmetric: only the lower triangle is stored and updated)
//   W' = W + U S^-1 (Y_x - A_x W)
// so that W' = (A'^T A' + lambda I)^-1 A'^T Y' exactly, whatever the chunking. O(k^2 r + k r^2) per block.
// New columns H (new enhancement nodes, N x m over the stored samples) enter by the block inverse:
//   G = P A^T H, S_h = H^T H + lambda I - H^T A G  (= R^T R + lambda G^T G + lambda I with R = H - A G),
//   P' = [P + G S_h^-1 G^T, -G S_h^-1; -S_h^-1 G^T, S_h^-1],  W' = [W - G W_h; W_h], W_h = S_h^-1 H^T (Y - A W).
#include <Eigen/Core>

namespace bls {

class RecursiveRidge {
 public:
  RecursiveRidge() = default;
  /// P from the batch system (k x k, symmetric positive definite).
  explicit RecursiveRidge(Eigen::MatrixXd P);

  Eigen::Index size() const { return p_.rows(); }
  /// P as a full symmetric matrix.
  Eigen::MatrixXd inverseGram() const;

  /// Folds in the rows A_x (r x k) with targets Y_x (r x q); W is k x q.
  void appendRows(const Eigen::MatrixXd& Ax, const Eigen::MatrixXd& Yx, Eigen::MatrixXd& W);
  /// One row a (k-vector) with target y (q-vector): the O(k^2), allocation-free path.
  void appendRow(const Eigen::Ref<const Eigen::VectorXd>& a, const Eigen::Ref<const Eigen::RowVectorXd>& y,
                 Eigen::MatrixXd& W);
  /// Adds the columns H (N x m) to the stored samples' matrix A (N x k) with targets Y (N x q).
  void appendColumns(const Eigen::MatrixXd& A, const Eigen::MatrixXd& H, const Eigen::MatrixXd& Y,
                     double lambda, Eigen::MatrixXd& W);

 private:
  Eigen::MatrixXd p_;  ///< lower triangle valid
  Eigen::VectorXd u_;  ///< workspace for appendRow
};

/// Batch ridge solve of min |A W - Y|^2 + lambda |W|^2 without forming an inverse: Cholesky of A^T A + lambda I
/// when N >= k, of A A^T + lambda I (W = A^T alpha) when N < k; lambda = 0 falls back to the minimum-norm
/// least-squares solution by complete orthogonal decomposition with relative tolerance `tol`.
Eigen::MatrixXd ridgeSolve(const Eigen::MatrixXd& A, const Eigen::MatrixXd& Y, double lambda, double tol);

/// P = (A^T A + lambda I)^-1 for the recursive state (lambda > 0), symmetric.
Eigen::MatrixXd ridgeInverseGram(const Eigen::MatrixXd& A, double lambda);

}  // namespace bls
