#pragma once
// The forcing term of a rollout (paper eq. 4-5 and 13) for one fixed transform M:
//   M f(s) = s * sum_i phi_i(s) (M w_i) = s * (sum_i psi_i(s) m_i) / (sum_i psi_i(s)),   m_i = M w_i.
// M W is formed once here, so an evaluation is one pass over the active window of bases: one
// exponential per active basis, shared by all D dimensions, then D weighted sums and one division.
// The window and the underflow guard are those of dmp::BasisEvaluator (exponents shifted by their
// minimum; bases more than exp(-40) below the cell owner dropped), so the result equals the
// normalize-then-sum evaluation to rounding (about 1e-15 relative, tested against the full sum).
#include <Eigen/Core>
#include <vector>

#include "dmp/basis.hpp"

namespace dmp {

class ForcingEvaluator {
 public:
  ForcingEvaluator() = default;
  /// weights: D x N (N = basis size); transform: D x D. Throws std::invalid_argument on mismatch.
  ForcingEvaluator(const BasisSpec& basis, const Eigen::MatrixXd& weights, const Eigen::MatrixXd& transform);

  /// Writes M f(s) (D values) to `out`. Allocates nothing. Remembers the basis cell of s, so a
  /// sequence of nearby phases (a rollout) finds its window in O(1).
  void evaluate(double s, double* out);
  /// Two phases at once (an RK4 step's midpoint and end): one pass when they share a basis cell.
  void evaluate(double s1, double* out1, double s2, double* out2);
  int dimension() const { return dimension_; }

 private:
  void evaluate(const double* s, double* const* out, int phases);

  BasisEvaluator basis_;              // cells and their windows
  std::vector<double> centers_, widths_;  // the basis, padded at the end
  std::vector<double> transformed_;   // (M W; 1...1), (D+1) x N column-major, padded with zeros
  std::vector<int> first_, count_;    // per cell: the window rounded up to whole SIMD registers
  std::vector<double> psi_, scratch_;  // sized once
  int dimension_ = 0;
  int cell_hint_ = 0;
};

}  // namespace dmp
