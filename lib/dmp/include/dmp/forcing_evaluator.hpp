#pragma once
// The forcing term of a rollout (paper eq. 4-5 and 13) for one fixed transform M:
//   M f(s) = s * sum_i phi_i(s) (M w_i) = s * (sum_i psi_i(s) m_i) / (sum_i psi_i(s)),   m_i = M w_i.
// M W is formed once here, so an evaluation is one pass over the active window of bases: one
// exponential per active basis, shared by all D dimensions and the normalization, then one division.
// Windows are those of dmp::BasisEvaluator with terms below exp(-34) = 1.7e-15 of the cell owner's
// dropped, padded to whole SIMD registers; exponents are shifted by the owner's (its term is 1, so
// nothing underflows as s -> 0). The result equals the plain normalize-then-sum of every basis to
// about 1e-15 of s max_i |M w_i| (tested against a long-double reference). Not thread-safe: evaluate()
// updates a cell hint and a scratch buffer (one evaluator per rollout).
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
  void evaluateInCell(int cell, const double* s, double* const* out, int phases);

  BasisEvaluator basis_;              // cells and their windows
  std::vector<double> centers_, widths_;  // the basis, padded at the end
  std::vector<double> transformed_;   // (M W; 1...1), (D+1) x N column-major, padded with zeros
  std::vector<int> first_, count_;    // per cell: the window rounded up to whole SIMD registers
  std::vector<char> shift_by_min_;    // per cell: exponents could overflow relative to the owner's
  std::vector<double> psi_, scratch_;  // sized once
  int dimension_ = 0;
  int cell_hint_ = 0;
};

}  // namespace dmp
