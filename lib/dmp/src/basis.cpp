#include "dmp/basis.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "fast_exp.hpp"

namespace dmp {
namespace {

// min over s in [lo, hi] of h_j (s - c_j)^2 - h_i (s - c_i)^2 (a quadratic in s).
double minExponentGap(double lo, double hi, double cj, double hj, double ci, double hi_w) {
  auto gap = [&](double s) { return hj * (s - cj) * (s - cj) - hi_w * (s - ci) * (s - ci); };
  double best = std::min(gap(lo), gap(hi));
  const double a = hj - hi_w;  // leading coefficient
  if (a > 0) {
    const double vertex = (hj * cj - hi_w * ci) / a;
    if (vertex > lo && vertex < hi) best = std::min(best, gap(vertex));
  }
  return best;
}

}  // namespace

BasisSpec makeBasis(int count, double alpha, double overlap) {
  if (count < 2) throw std::invalid_argument("basis count must be at least 2, got " + std::to_string(count));
  if (!(alpha > 0) || !std::isfinite(alpha)) throw std::invalid_argument("alpha must be positive");
  if (!(overlap > 0 && overlap < 1)) throw std::invalid_argument("basis overlap must be in (0, 1)");
  BasisSpec basis;
  basis.centers.resize(count);
  basis.widths.resize(count);
  for (int i = 0; i < count; ++i) basis.centers(i) = std::exp(-alpha * i / (count - 1));
  for (int i = 0; i + 1 < count; ++i) {
    const double spacing = basis.centers(i) - basis.centers(i + 1);
    basis.widths(i) = -std::log(overlap) / (spacing * spacing);
  }
  basis.widths(count - 1) = basis.widths(count - 2);
  return basis;
}

void checkBasis(const BasisSpec& basis) {
  if (basis.centers.size() < 2) throw std::invalid_argument("basis needs at least 2 functions");
  if (basis.widths.size() != basis.centers.size())
    throw std::invalid_argument("basis has " + std::to_string(basis.centers.size()) + " centers but " +
                                std::to_string(basis.widths.size()) + " widths");
  for (int i = 0; i < basis.size(); ++i) {
    const double c = basis.centers(i), h = basis.widths(i);
    if (!std::isfinite(c) || c <= 0 || c > 1)
      throw std::invalid_argument("basis center " + std::to_string(i) + " must be in (0, 1]");
    if (!std::isfinite(h) || h <= 0)
      throw std::invalid_argument("basis width " + std::to_string(i) + " must be positive");
    if (i > 0 && !(c < basis.centers(i - 1)))
      throw std::invalid_argument("basis centers must be strictly decreasing (index " + std::to_string(i) + ")");
  }
}

BasisEvaluator::BasisEvaluator(const BasisSpec& basis, double exponent_cutoff) {
  checkBasis(basis);
  if (!(exponent_cutoff > 0)) throw std::invalid_argument("basis exponent cutoff must be positive");
  const int n = basis.size();
  centers_.assign(basis.centers.data(), basis.centers.data() + n);
  widths_.assign(basis.widths.data(), basis.widths.data() + n);
  // Cell i: the phases nearest to center i. The phase never exceeds 1 and never drops below 0.
  cell_upper_.resize(n + 1);
  cell_upper_[0] = std::max(1.0, centers_[0]);
  for (int i = 1; i < n; ++i) cell_upper_[i] = 0.5 * (centers_[i - 1] + centers_[i]);
  cell_upper_[n] = 0.0;
  first_.resize(n);
  count_.resize(n);
  lead_.assign(n, 0.0);
  for (int i = 0; i < n; ++i) {
    const double lo = cell_upper_[i + 1], hi = cell_upper_[i];
    int first = i, last = i;
    for (int j = 0; j < n; ++j) {
      const double gap = minExponentGap(lo, hi, centers_[j], widths_[j], centers_[i], widths_[i]);
      lead_[i] = std::max(lead_[i], -gap);
      if (gap <= exponent_cutoff) {
        first = std::min(first, j);
        last = std::max(last, j);
      }
    }
    first_[i] = first;
    count_[i] = last - first + 1;
    max_window_ = std::max(max_window_, count_[i]);
  }
}

int BasisEvaluator::cellOf(double s) const {
  // Cells are ordered by decreasing phase: find the first cell whose lower bound is below s.
  int lo = 0, hi = size() - 1;
  while (lo < hi) {
    const int mid = (lo + hi) / 2;
    if (s > cell_upper_[mid + 1]) hi = mid;
    else lo = mid + 1;
  }
  return lo;
}

BasisWindow BasisEvaluator::evaluate(double s, double* phi) const {
  const int cell = cellOf(s);
  const int first = first_[cell], count = count_[cell];
  double min_exponent = std::numeric_limits<double>::infinity();
  for (int j = 0; j < count; ++j) {
    const double delta = s - centers_[first + j];
    phi[j] = widths_[first + j] * delta * delta;
    min_exponent = std::min(min_exponent, phi[j]);
  }
  for (int j = 0; j < count; ++j) phi[j] = min_exponent - phi[j];
  detail::expBatch(phi, count);
  double sum = 0;
  for (int j = 0; j < count; ++j) sum += phi[j];
  const double inv = 1.0 / sum;
  for (int j = 0; j < count; ++j) phi[j] *= inv;
  return {first, count};
}

}  // namespace dmp
