// Savitzky-Golay smoothing and differentiation of demonstrations on a uniform grid.
//
// A window of 2 half + 1 samples at offsets x = lo..hi (in samples) around sample i is fitted by a
// polynomial p(x) = sum_q a_q x^q of degree <= 3 in least squares; the smoothed value, velocity and
// acceleration at i are a_0, a_1 / dt and 2 a_2 / dt^2. Each a_q is a fixed linear combination of the
// window's samples (row q of the pseudo-inverse of the Vandermonde matrix), so the interior is three
// FIR filters and only the 2 half end samples, whose windows are shifted inwards, need their own rows.
// Cost: O(n w) multiply-adds for the filters (w = window length), O(half w degree^2) for the rows.
#include <Eigen/QR>
#include <algorithm>
#include <cmath>

#include "dmp/demo.hpp"

namespace dmp {
namespace {

// Rows 0..2 of the least-squares polynomial fit over window offsets [lo, hi] (in samples), evaluated at
// offset 0: value, first and second derivative (per sample, per sample^2). The abscissae are scaled
// to u = x / scale (|u| <= 2) so the Vandermonde matrix is well conditioned; a thin QR gives the
// pseudo-inverse R^-1 Q^T without forming a w x w matrix.
Eigen::Matrix<double, 3, Eigen::Dynamic> savitzkyGolayRows(int lo, int hi, int degree) {
  const int width = hi - lo + 1;
  const double scale = std::max(1.0, 0.5 * (hi - lo));
  Eigen::MatrixXd V(width, degree + 1);
  for (int j = 0; j < width; ++j) {
    const double u = (lo + j) / scale;
    double power = 1;
    for (int q = 0; q <= degree; ++q, power *= u) V(j, q) = power;
  }
  const Eigen::HouseholderQR<Eigen::MatrixXd> qr(V);
  const Eigen::MatrixXd q_thin = qr.householderQ() * Eigen::MatrixXd::Identity(width, degree + 1);
  const auto R = qr.matrixQR().topLeftCorner(degree + 1, degree + 1).triangularView<Eigen::Upper>();
  const Eigen::MatrixXd pinv = R.solve(q_thin.transpose());  // (degree + 1) x width
  Eigen::Matrix<double, 3, Eigen::Dynamic> rows = Eigen::Matrix<double, 3, Eigen::Dynamic>::Zero(3, width);
  for (int q = 0; q <= std::min(degree, 2); ++q)
    rows.row(q) = pinv.row(q) * ((q == 2 ? 2.0 : 1.0) / std::pow(scale, q));
  return rows;
}

// Linear interpolation of `values` (D x n at `times`) onto `grid`.
Eigen::MatrixXd resample(const Eigen::VectorXd& times, const Eigen::MatrixXd& values, const Eigen::VectorXd& grid) {
  Eigen::MatrixXd out(values.rows(), grid.size());
  Eigen::Index seg = 0;
  for (Eigen::Index i = 0; i < grid.size(); ++i) {
    while (seg + 2 < times.size() && times(seg + 1) < grid(i)) ++seg;
    const double u = std::clamp((grid(i) - times(seg)) / (times(seg + 1) - times(seg)), 0.0, 1.0);
    out.col(i) = (1 - u) * values.col(seg) + u * values.col(seg + 1);
  }
  return out;
}

}  // namespace

PreparedDemo prepareDemo(const Demo& demo, const SmoothingOptions& options) {
  PreparedDemo out;
  out.source = demo.source;
  const Eigen::Index n = demo.t_s.size();
  out.raw_t_s = demo.t_s.array() - demo.t_s(0);
  out.raw_position = demo.position;
  out.duration_s = out.raw_t_s(n - 1);
  out.dt_s = out.duration_s / static_cast<double>(n - 1);
  out.t_s = Eigen::VectorXd::LinSpaced(n, 0.0, out.duration_s);
  const double max_jitter = (out.raw_t_s - out.t_s).cwiseAbs().maxCoeff();
  Eigen::MatrixXd resampled;
  if (max_jitter > 1e-9 * out.duration_s) resampled = resample(out.raw_t_s, demo.position, out.t_s);
  const Eigen::MatrixXd& uniform = resampled.size() > 0 ? resampled : demo.position;
  int degree = std::max(2, options.degree);
  const double window_s = options.window_s > 0 ? options.window_s : 0.05 * out.duration_s;
  int half = std::max((degree + 1) / 2, static_cast<int>(std::lround(0.5 * window_s / out.dt_s)));
  half = std::min<int>(half, static_cast<int>((n - 1) / 2));
  degree = std::min(degree, 2 * half);
  out.window_s = 2 * half * out.dt_s;
  const int width = 2 * half + 1;

  const Eigen::Index D = demo.position.rows();
  const double inv_dt = 1.0 / out.dt_s, inv_dt2 = inv_dt * inv_dt;
  const double derivative_scale[3] = {1.0, inv_dt, inv_dt2};
  Eigen::MatrixXd* outputs[3] = {&out.position, &out.velocity, &out.acceleration};

  // Interior: three FIR filters, one tap at a time over all samples. A range of columns of a D x n
  // column-major matrix is contiguous, so each tap is one vectorized axpy of D (n - 2 half) values.
  const Eigen::Index inner = n - 2 * half;
  const auto interior = savitzkyGolayRows(-half, half, degree);
  for (int q = 0; q < 3; ++q) {
    Eigen::MatrixXd& filtered = *outputs[q];
    filtered.setZero(D, n);
    for (int k = 0; k < width; ++k) filtered.middleCols(half, inner) += interior(q, k) * uniform.middleCols(k, inner);
    filtered.middleCols(half, inner) *= derivative_scale[q];
  }
  // Ends: the window shifted inwards, the fit evaluated off-centre.
  for (Eigen::Index i = 0; i < n; ++i) {
    if (i == half) i = n - half;  // jump over the interior, [half, n - 1 - half]
    if (i >= n) break;
    const Eigen::Index first = std::clamp<Eigen::Index>(i - half, 0, n - 1 - 2 * half);
    const auto rows = savitzkyGolayRows(static_cast<int>(first - i), static_cast<int>(first - i + 2 * half), degree);
    const auto window = uniform.middleCols(first, width);
    for (int q = 0; q < 3; ++q) outputs[q]->col(i) = window * rows.row(q).transpose() * derivative_scale[q];
  }
  out.start = out.position.col(0);
  out.goal = out.position.col(n - 1);
  return out;
}

}  // namespace dmp
