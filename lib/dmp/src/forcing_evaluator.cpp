#include "dmp/forcing_evaluator.hpp"

#include <algorithm>
#include <stdexcept>

#include "fast_exp.hpp"

namespace dmp {
namespace {

using detail::kLanes;  // windows are padded to a multiple of this (one AVX register of doubles)
constexpr int kStackRows = 16;  // D + 1 up to this: the sums live on the stack
// Terms more than exp(-34) = 1.7e-15 below the cell owner's are dropped: the forcing stays within
// 1e-14 relative of the full sum (tested), and windows of 50 bases fit 16 lanes instead of 20.
constexpr double kExponentCutoff = 34.0;
// exp(600) = 4e260: window sums of such terms stay finite. Cells whose exponents can lead the
// owner's by more shift by the window's minimum instead (a per-evaluation min; never needed for
// makeBasis() bases).
constexpr double kMaxLead = 600.0;

// The window sums for P phases s[p] sharing one window of `count` bases (a multiple of kLanes):
//   acc[p rows + r] = sum_j psi_pj m[j rows + r],   psi_pj = exp(own[p] - h_j (s[p] - c_j)^2),
// then out[p][r] = s[p] acc[p rows + r] / acc[p rows + D] (D = rows - 1). All exponents first, one
// exp batch over them, then the sums: the exps are independent work that the vectorizer and the
// core overlap best this way (feeding each block's exps straight into its sums measured 25 % slower).
// (__restrict: no two arrays overlap, which spares the vectorizer its run-time overlap checks.)
template <int P>
inline __attribute__((always_inline)) void forcingInWindow(const double* __restrict c, const double* __restrict h,
                                                           const double* __restrict m, int rows, const double* s,
                                                           const double* own, int count, double* __restrict psi,
                                                           double* __restrict acc, double* const* out) {
  double* psi1 = psi + count;
  for (int j = 0; j < count; ++j) {
    const double delta0 = s[0] - c[j];
    psi[j] = own[0] - h[j] * delta0 * delta0;
    if (P == 2) {
      const double delta1 = s[1] - c[j];
      psi1[j] = own[1] - h[j] * delta1 * delta1;
    }
  }
  detail::fastExpBatch(psi, P * count);
  const int D = rows - 1;
  for (int p = 0; p < P; ++p, psi += count, acc += rows) {
    if (rows == kLanes) {  // D = 3 plus the normalization row: one register per basis
      using detail::Lanes;
      Lanes even = {}, odd = {};  // two chains: half the latency of the adds
      for (int j = 0; j < count; j += 2) {
        even += psi[j] * detail::loadLanes(m + j * kLanes);
        odd += psi[j + 1] * detail::loadLanes(m + (j + 1) * kLanes);
      }
      const Lanes sum = even + odd;
      const double scale = s[p] / sum[D];
      for (int r = 0; r < kLanes - 1; ++r) out[p][r] = scale * sum[r];
    } else {
      std::fill(acc, acc + rows, 0.0);
      for (int j = 0; j < count; ++j)
        for (int r = 0; r < rows; ++r) acc[r] += psi[j] * m[j * rows + r];
      const double scale = s[p] / acc[D];
      for (int r = 0; r < D; ++r) out[p][r] = scale * acc[r];
    }
  }
}

// The hot loop of a rollout step, cloned per instruction set (simd.hpp). psi: 2 count doubles;
// acc: 2 rows doubles (used for D != 3).
DMP_SIMD_CLONES void windowForcing(const double* c, const double* h, const double* m, int rows, const double* s,
                                   const double* own, int phases, int count, double* psi, double* acc,
                                   double* const* out) {
  if (phases == 2) forcingInWindow<2>(c, h, m, rows, s, own, count, psi, acc, out);
  else forcingInWindow<1>(c, h, m, rows, s, own, count, psi, acc, out);
}

}  // namespace

ForcingEvaluator::ForcingEvaluator(const BasisSpec& basis, const Eigen::MatrixXd& weights,
                                   const Eigen::MatrixXd& transform)
    : basis_(basis, kExponentCutoff), dimension_(static_cast<int>(weights.rows())) {
  if (weights.cols() != basis.size()) throw std::invalid_argument("forcing weights must have one column per basis");
  if (transform.rows() != weights.rows() || transform.cols() != weights.rows())
    throw std::invalid_argument("forcing transform must be D x D");
  const int n = basis.size();
  // Column i = (M w_i, 1): the trailing 1 accumulates sum psi (the normalization) in the same pass.
  // The basis arrays get kLanes - 1 trailing copies of the last basis with zero weight and zero
  // mass, so a window padded past the end reads defined values that add exactly nothing.
  const int padded_n = n + kLanes - 1;
  Eigen::MatrixXd columns = Eigen::MatrixXd::Zero(dimension_ + 1, padded_n);
  columns.leftCols(n).topRows(dimension_) = transform * weights;
  columns.leftCols(n).bottomRows(1).setOnes();
  transformed_.assign(columns.data(), columns.data() + columns.size());
  centers_.assign(basis.centers.data(), basis.centers.data() + n);
  widths_.assign(basis.widths.data(), basis.widths.data() + n);
  centers_.resize(padded_n, centers_.back());
  widths_.resize(padded_n, widths_.back());
  // Windows grow to a multiple of kLanes, into real neighbouring bases where there are any (their
  // terms are tiny but exact), else into the zero padding.
  first_.resize(n);
  count_.resize(n);
  shift_by_min_.resize(n);
  int widest = 0;
  for (int cell = 0; cell < n; ++cell) {
    const BasisWindow w = basis_.cellWindow(cell);
    const int count = (w.count + kLanes - 1) / kLanes * kLanes;
    first_[cell] = std::max(0, std::min(w.first, n - count));
    count_[cell] = count;
    shift_by_min_[cell] = basis_.cellLead(cell) > kMaxLead;
    widest = std::max(widest, count);
  }
  psi_.resize(static_cast<std::size_t>(2 * widest));
  if (dimension_ + 1 > kStackRows) scratch_.resize(static_cast<std::size_t>(2 * (dimension_ + 1)));
}

void ForcingEvaluator::evaluate(double s, double* out) {
  cell_hint_ = basis_.cellOf(s, cell_hint_);
  evaluateInCell(cell_hint_, &s, &out, 1);
}

void ForcingEvaluator::evaluate(double s1, double* out1, double s2, double* out2) {
  // Phases in one cell share a window and one pass; otherwise one pass each.
  const int cell1 = basis_.cellOf(s1, cell_hint_);
  cell_hint_ = basis_.cellOf(s2, cell1);
  const double s[2] = {s1, s2};
  double* out[2] = {out1, out2};
  if (cell1 == cell_hint_) {
    evaluateInCell(cell1, s, out, 2);
  } else {
    evaluateInCell(cell1, s, out, 1);
    evaluateInCell(cell_hint_, s + 1, out + 1, 1);
  }
}

void ForcingEvaluator::evaluateInCell(int cell, const double* s, double* const* out, int phases) {
  // Exponents relative to the cell owner's: its term is exactly 1, so the normalization never
  // underflows (s -> 0 in run-on), and no term can overflow (no exponent falls more than kMaxLead
  // below it in this cell; where one could, relative to the window's smallest instead).
  const int first = first_[cell], count = count_[cell], rows = dimension_ + 1;
  double own_exponent[2];
  for (int p = 0; p < phases; ++p) {
    const double own_delta = s[p] - centers_[cell];
    own_exponent[p] = widths_[cell] * own_delta * own_delta;
    if (shift_by_min_[cell])
      for (int j = first; j < first + count; ++j) {
        const double delta = s[p] - centers_[j];
        own_exponent[p] = std::min(own_exponent[p], widths_[j] * delta * delta);
      }
  }
  double stack_sums[2 * kStackRows];
  double* sums = rows <= kStackRows ? stack_sums : scratch_.data();
  windowForcing(centers_.data() + first, widths_.data() + first,
                transformed_.data() + static_cast<std::ptrdiff_t>(first) * rows, rows, s, own_exponent, phases,
                count, psi_.data(), sums, out);
}

}  // namespace dmp
