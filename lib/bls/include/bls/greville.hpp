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
// Blocks of rows are folded in one row at a time: the block form B = C+ of eq. 19 is only exact when C has
// full row rank or is zero, and a block mixing new and old directions has neither.
#include <Eigen/Core>

namespace bls {

/// A, A+ and the number of rows used, stored column-per-row (A^T and A+ are both k x capacity) so that
/// appending a row writes one contiguous column and never reallocates until the capacity doubles.
class GrevilleState {
 public:
  GrevilleState() = default;
  /// Starts from A (N x k) and its pseudo-inverse (k x N).
  GrevilleState(const Eigen::MatrixXd& A, const Eigen::MatrixXd& A_pinv);

  Eigen::Index rows() const { return rows_; }
  Eigen::Index cols() const { return a_t_.rows(); }
  /// A (N x k) and A+ (k x N) as dense copies, for inspection and tests.
  Eigen::MatrixXd matrix() const { return a_t_.leftCols(rows_).transpose(); }
  Eigen::MatrixXd pseudoInverse() const { return pinv_.leftCols(rows_); }

  /// Appends the row a (given as a k-vector) and updates A+ and W (k x q) for the target row y (q-vector).
  /// Returns true if the first branch (a new direction) was taken.
  bool appendRow(const Eigen::Ref<const Eigen::VectorXd>& a, const Eigen::Ref<const Eigen::RowVectorXd>& y,
                 Eigen::MatrixXd& W, double tol);

  /// Appends the column h (N-vector) to A and updates A+ and W (a new zero-initialized row of W is filled):
  ///   d = A+ h, c = h - A d, b^T = c+ if |c| > tol |h| else d^T A+ / (1 + d^T d),
  ///   A'+ = [A+ - d b^T; b^T], W' = [W - d b^T Y; b^T Y].  Y is N x q (the stored targets).
  /// Returns true if the first branch was taken.
  bool appendColumn(const Eigen::Ref<const Eigen::VectorXd>& h, const Eigen::MatrixXd& Y, Eigen::MatrixXd& W,
                    double tol);

 private:
  void reserveRows(Eigen::Index needed);

  Eigen::MatrixXd a_t_;   ///< k x capacity; columns [0, rows_) are A^T
  Eigen::MatrixXd pinv_;  ///< k x capacity; columns [0, rows_) are A+
  Eigen::Index rows_ = 0;
  Eigen::VectorXd d_, c_, b_, e_;  ///< workspaces, sized once per shape
};

/// Moore-Penrose pseudo-inverse by complete orthogonal decomposition; pivots below tol * (largest) count as 0.
Eigen::MatrixXd pseudoInverse(const Eigen::MatrixXd& A, double tol);

}  // namespace bls
