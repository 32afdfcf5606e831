#include "dmp/forcing_evaluator.hpp"

#include <algorithm>
#include <cstring>
#include <stdexcept>

#include "fast_exp.hpp"

namespace dmp {
namespace {

constexpr int kLanes = 4;       // windows are padded to a multiple of this (one AVX2 register of doubles)
constexpr int kStackRows = 16;  // D + 1 up to this: the sums live on the stack
// Terms more than exp(-34) = 1.7e-15 below the cell owner's are dropped: the forcing stays within
// 1e-14 relative of the full sum (tested), and windows of 50 bases fit 16 lanes instead of 20.
constexpr double kExponentCutoff = 34.0;
// exp(600) = 4e260: window sums of such terms stay finite. Cells whose exponents can lead the
// owner's by more shift by the window's minimum instead (a per-evaluation min; never needed for
// makeBasis() bases).
constexpr double kMaxLead = 600.0;

// For each of `phases` phases s[p] sharing one window (length a multiple of kLanes):
//   acc[p rows + r] = sum_j psi_pj m[j rows + r],   psi_pj = exp(own[p] - h_j (s[p] - c_j)^2).
// The hot loop of a rollout step (AVX2 and baseline clones, see fast_exp.hpp).
DMP_SIMD_CLONES void windowSums(const double* c, const double* h, const double* m, int rows, const double* s,
                const double* own_exponent, int phases, int count, double* psi, double* acc) {
  for (int p = 0; p < phases; ++p)
    for (int j = 0; j < count; ++j) {
      const double delta = s[p] - c[j];
      psi[p * count + j] = own_exponent[p] - h[j] * delta * delta;
    }
  detail::fastExpBatch(psi, phases * count);  // one batch: more independent work per loop
  for (int p = 0; p < phases; ++p, psi += count, acc += rows) {
    if (rows == kLanes) {  // D = 3 plus the normalization row: one register per basis
      using Lanes = double __attribute__((vector_size(kLanes * sizeof(double))));
      Lanes even = {}, odd = {};  // two chains: half the latency of the adds
      for (int j = 0; j < count; j += 2) {
        Lanes a, b;
        std::memcpy(&a, m + j * kLanes, sizeof a);
        std::memcpy(&b, m + (j + 1) * kLanes, sizeof b);
        even += psi[j] * a;
        odd += psi[j + 1] * b;
      }
      const Lanes sum = even + odd;
      std::memcpy(acc, &sum, sizeof sum);
    } else {
      std::fill(acc, acc + rows, 0.0);
      for (int j = 0; j < count; ++j)
        for (int r = 0; r < rows; ++r) acc[r] += psi[j] * m[j * rows + r];
    }
  }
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

void ForcingEvaluator::evaluate(double s, double* out) { evaluate(&s, &out, 1); }

void ForcingEvaluator::evaluate(double s1, double* out1, double s2, double* out2) {
  const double s[2] = {s1, s2};
  double* out[2] = {out1, out2};
  evaluate(s, out, 2);
}

void ForcingEvaluator::evaluate(const double* s, double* const* out, int phases) {
  // Phases in one cell share a window and one pass; otherwise one pass each.
  int cell[2] = {0, 0};
  for (int p = 0; p < phases; ++p) cell_hint_ = cell[p] = basis_.cellOf(s[p], cell_hint_);
  if (phases == 2 && cell[0] != cell[1]) {
    evaluate(s, out, 1);
    evaluate(s + 1, out + 1, 1);
    return;
  }
  const int first = first_[cell[0]], rows = dimension_ + 1;
  // Exponents relative to the cell owner's: its term is exactly 1, so the normalization never
  // underflows (s -> 0 in run-on), and no term can overflow (no exponent falls more than kMaxLead
  // below it in this cell; where one could, relative to the window's smallest instead).
  const int count = count_[cell[0]];
  double own_exponent[2];
  for (int p = 0; p < phases; ++p) {
    const double own_delta = s[p] - centers_[cell[0]];
    own_exponent[p] = widths_[cell[0]] * own_delta * own_delta;
    if (shift_by_min_[cell[0]])
      for (int j = first; j < first + count; ++j) {
        const double delta = s[p] - centers_[j];
        own_exponent[p] = std::min(own_exponent[p], widths_[j] * delta * delta);
      }
  }
  double stack_sums[2 * kStackRows];
  double* sums = rows <= kStackRows ? stack_sums : scratch_.data();
  windowSums(centers_.data() + first, widths_.data() + first,
             transformed_.data() + static_cast<std::ptrdiff_t>(first) * rows, rows, s, own_exponent, phases,
             count, psi_.data(), sums);
  for (int p = 0; p < phases; ++p) {
    const double scale = s[p] / sums[p * rows + dimension_];
    for (int r = 0; r < dimension_; ++r) out[p][r] = scale * sums[p * rows + r];
  }
}

}  // namespace dmp
