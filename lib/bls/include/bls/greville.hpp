#pragma once
// Greville's update of the Moore-Penrose pseudo-inverse when rows (paper eq. 17-20) or columns (the original
// BLS's new enhancement nodes) are appended to a matrix, with the least-squares weights W = A+ Y carried along.
//
// Row append, A' = [A; a] with a a 1 x k row (written here as the column vector a^T):
//   d^T = a A+              (1 x N)    eq. 17
//   c   = a - d^T A         (1 x k)    eq. 18: the part of a outside the row space of A
//   b   = c+ = c^T / (c c^T)                  if |c| > tol |a|      eq. 19, first branch
//   b   = A+ d / (1 + d^T d)                  otherwise             eq. 19, second branch (note the plus sign)
//   A'+ = [A+ - b d^T | b]
//   W'  = W + b (y - a W)                                           eq. 20
// Nothing here needs A or A+ themselves, only k x k products: with P = A+ A and G = A+ A+^T,
//   d^T A = a P,   A+ d = G a^T,   d^T d = a G a^T,
// so c = a - a P, the second branch is b = G a^T / (1 + a G a^T), and from A'+ above (A' = [A; a])
//   P' = A'+ A' = P + b c
//   G' = A'+ A'+^T = G - b a G - G a^T b^T + (1 + a G a^T) b b^T   (second branch: G - G a^T a G / (1 + a G a^T))
// in both branches. The state is O(k^2) whatever the number of rows, and a row costs O(k^2). This is the
// A, A+ recursion itself, rewritten: in exact arithmetic it gives the same W row for row. In particular a
// second-branch row with a small nonzero c (below the tolerance) is kept as given in A, so P is A+ A with A
// unprojected: symmetric and a projector only while every such c is 0 (tests/tasks/bls_policy_test.cpp).
// Blocks of rows are folded in one row at a time: the block form B = C+ of eq. 19 is only exact when C has
// full row rank or is zero, and a block mixing new and old directions has neither.
#include <Eigen/Core>

namespace bls {

/// P = A+ A (k x k, full) and G = A+ A+^T (k x k, symmetric, lower triangle stored) of the rows so far.
class GrevilleState {
 public:
  GrevilleState() = default;
  /// No rows yet: P = G = 0 (k x k).
  explicit GrevilleState(Eigen::Index k);
  /// From stored P and G (k x k; only G's lower triangle is read).
  GrevilleState(Eigen::MatrixXd P, Eigen::MatrixXd G);
  /// From A (N x k) and its pseudo-inverse (k x N).
  static GrevilleState fromPseudoInverse(const Eigen::MatrixXd& A, const Eigen::MatrixXd& A_pinv);

  Eigen::Index cols() const { return p_.rows(); }
  /// P = A+ A and G = A+ A+^T as full matrices.
  Eigen::MatrixXd pinvTimesA() const;
  Eigen::MatrixXd pinvGram() const;

  /// Appends the row a (given as a k-vector) and updates W (k x q) for the target row y (q-vector).
  /// Returns true if the first branch (a new direction) was taken. Allocation-free after the first call.
  bool appendRow(const Eigen::Ref<const Eigen::VectorXd>& a, const Eigen::Ref<const Eigen::RowVectorXd>& y,
                 Eigen::MatrixXd& W, double tol);

 private:
  Eigen::MatrixXd p_;  ///< full
  Eigen::MatrixXd g_;  ///< lower triangle valid
  Eigen::VectorXd c_, a_d_, e_, ga_, b_;  ///< workspaces, sized once per shape
  Eigen::RowVectorXd residual_;
};

/// Greville's column update on explicit A (N x k) and A+ (k x N): appends the column h (N-vector) to A and
/// updates A+ and W (a new row of W is filled) for the targets Y (N x q):
///   d = A+ h, c = h - A d, b^T = c+ if |c| > tol |h| else d^T A+ / (1 + d^T d),
///   A'+ = [A+ - d b^T; b^T], W' = [W - d b^T Y; b^T Y].
/// Returns true if the first branch was taken. New columns need every sample's row, so this works on A itself.
bool appendColumn(Eigen::MatrixXd& A, Eigen::MatrixXd& A_pinv, const Eigen::Ref<const Eigen::VectorXd>& h,
                  const Eigen::MatrixXd& Y, Eigen::MatrixXd& W, double tol);

/// Moore-Penrose pseudo-inverse by complete orthogonal decomposition; pivots below tol * (largest) count as 0.
Eigen::MatrixXd pseudoInverse(const Eigen::MatrixXd& A, double tol);

}  // namespace bls
