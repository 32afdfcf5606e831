#include "moment_reduction.hpp"

#include <algorithm>
#include <cmath>

namespace sim::detail {
namespace {

constexpr int kMaxHeld = kMomentCount + 1;
// Moment entries are O(1) (positions over the face radius): a pivot below this is a dependent column. A
// mirror pair off by a tilt of the face (≤ 1e-6 in these worlds) counts as symmetric; the moments it then
// misses are of that order.
constexpr double kDependentPivot = 1e-6;

/// A null vector z of the held atoms' 6 x n moment matrix (Gauss–Jordan with partial pivoting; the first
/// column without a pivot gets z = 1, the other free ones 0). False when the columns are independent.
bool nullVector(const MomentAtom* held, int n, double z[kMaxHeld]) {
  double a[kMomentCount][kMaxHeld];
  for (int k = 0; k < n; ++k)
    for (int i = 0; i < kMomentCount; ++i) a[i][k] = held[k].moments[i];
  int pivot_col[kMomentCount];
  bool is_pivot[kMaxHeld] = {};
  int rank = 0;
  for (int c = 0; c < n && rank < kMomentCount; ++c) {
    int best = rank;
    for (int i = rank + 1; i < kMomentCount; ++i)
      if (std::abs(a[i][c]) > std::abs(a[best][c])) best = i;
    if (std::abs(a[best][c]) <= kDependentPivot) continue;
    for (int k = 0; k < n; ++k) std::swap(a[rank][k], a[best][k]);
    const double inv = 1.0 / a[rank][c];
    for (int k = 0; k < n; ++k) a[rank][k] *= inv;
    for (int i = 0; i < kMomentCount; ++i) {
      if (i == rank || a[i][c] == 0) continue;
      const double f = a[i][c];
      for (int k = 0; k < n; ++k) a[i][k] -= f * a[rank][k];
    }
    pivot_col[rank++] = c;
    is_pivot[c] = true;
  }
  if (rank == n) return false;
  int free_col = 0;
  while (is_pivot[free_col]) ++free_col;
  for (int k = 0; k < n; ++k) z[k] = 0;
  z[free_col] = 1;
  for (int r = 0; r < rank; ++r) z[pivot_col[r]] = -a[r][free_col];
  return true;
}

/// Moves the held weights along z until the first reaches zero and drops that atom (and any other at zero).
int dropAlong(MomentAtom* held, int n, double z[kMaxHeld]) {
  // The moment of order 0 is 1 for every atom, so Σz = 0 and z has a positive entry.
  int out = -1;
  double t = 0;
  for (int k = 0; k < n; ++k) {
    if (z[k] <= 0) continue;
    const double ratio = held[k].weight / z[k];
    if (out < 0 || ratio < t) {
      out = k;
      t = ratio;
    }
  }
  int kept = 0;
  for (int k = 0; k < n; ++k) {
    const double w = k == out ? 0.0 : held[k].weight - t * z[k];
    if (w <= 0) continue;
    held[kept] = held[k];
    held[kept++].weight = w;
  }
  return kept;
}

}  // namespace

void pointMoments(double x, double y, double out[kMomentCount]) {
  out[0] = 1;
  out[1] = x;
  out[2] = y;
  out[3] = x * x;
  out[4] = x * y;
  out[5] = y * y;
}

int reduceToSecondMoments(MomentAtom* atoms, int n) {
  MomentAtom held[kMaxHeld];
  int count = 0;
  double z[kMaxHeld];
  for (int i = 0; i < n; ++i) {
    if (atoms[i].weight <= 0) continue;
    held[count++] = atoms[i];
    while (nullVector(held, count, z)) count = dropAlong(held, count, z);
  }
  std::copy(held, held + count, atoms);
  return count;
}

bool weightsForMoments(MomentAtom* atoms, int k, const double target[kMomentCount]) {
  // Normal equations G w = b with G = Φᵀ Φ (k x k), b = Φᵀ target; Gaussian elimination with partial pivoting.
  double g[kMomentCount][kMomentCount + 1];
  for (int i = 0; i < k; ++i) {
    for (int j = 0; j < k; ++j) {
      double sum = 0;
      for (int m = 0; m < kMomentCount; ++m) sum += atoms[i].moments[m] * atoms[j].moments[m];
      g[i][j] = sum;
    }
    double rhs = 0;
    for (int m = 0; m < kMomentCount; ++m) rhs += atoms[i].moments[m] * target[m];
    g[i][k] = rhs;
  }
  for (int c = 0; c < k; ++c) {
    int best = c;
    for (int i = c + 1; i < k; ++i)
      if (std::abs(g[i][c]) > std::abs(g[best][c])) best = i;
    if (std::abs(g[best][c]) <= 1e-12) return false;  // the set is (nearly) dependent: reduce afresh
    for (int j = 0; j <= k; ++j) std::swap(g[c][j], g[best][j]);
    for (int i = c + 1; i < k; ++i) {
      const double f = g[i][c] / g[c][c];
      for (int j = c; j <= k; ++j) g[i][j] -= f * g[c][j];
    }
  }
  double w[kMomentCount];
  for (int i = k - 1; i >= 0; --i) {
    double sum = g[i][k];
    for (int j = i + 1; j < k; ++j) sum -= g[i][j] * w[j];
    w[i] = sum / g[i][i];
    if (!(w[i] > 0)) return false;
  }
  for (int m = 0; m < kMomentCount; ++m) {
    double sum = 0;
    for (int i = 0; i < k; ++i) sum += w[i] * atoms[i].moments[m];
    if (std::abs(sum - target[m]) > kMomentTolerance * target[0]) return false;
  }
  for (int i = 0; i < k; ++i) atoms[i].weight = w[i];
  return true;
}

}  // namespace sim::detail
