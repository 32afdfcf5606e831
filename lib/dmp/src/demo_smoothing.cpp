// Savitzky-Golay smoothing and differentiation of demonstrations on a uniform grid.
#include <Eigen/QR>
#include <algorithm>
#include <cmath>

#include "dmp/demo.hpp"

namespace dmp {
namespace {

// Rows 0..2 of the least-squares polynomial fit over window offsets [lo, hi] (in samples), evaluated at
// offset 0: value, first and second derivative (per sample, per sample^2).
Eigen::Matrix<double, 3, Eigen::Dynamic> savitzkyGolayRows(int lo, int hi, int degree) {
  const int width = hi - lo + 1;
  Eigen::MatrixXd V(width, degree + 1);
  for (int j = 0; j < width; ++j)
    for (int q = 0; q <= degree; ++q) V(j, q) = std::pow(static_cast<double>(lo + j), q);
  const Eigen::MatrixXd pinv = V.colPivHouseholderQr().solve(Eigen::MatrixXd::Identity(width, width));
  Eigen::Matrix<double, 3, Eigen::Dynamic> rows = Eigen::Matrix<double, 3, Eigen::Dynamic>::Zero(3, width);
  for (int q = 0; q <= std::min(degree, 2); ++q) rows.row(q) = pinv.row(q) * (q == 2 ? 2.0 : 1.0);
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
  const Eigen::MatrixXd uniform = max_jitter > 1e-9 * out.duration_s ? resample(out.raw_t_s, demo.position, out.t_s)
                                                                     : demo.position;
  int degree = std::max(2, options.degree);
  const double window_s = options.window_s > 0 ? options.window_s : 0.05 * out.duration_s;
  int half = std::max((degree + 1) / 2, static_cast<int>(std::lround(0.5 * window_s / out.dt_s)));
  half = std::min<int>(half, static_cast<int>((n - 1) / 2));
  degree = std::min(degree, 2 * half);
  out.window_s = 2 * half * out.dt_s;

  const Eigen::Index D = demo.position.rows();
  out.position.resize(D, n);
  out.velocity.resize(D, n);
  out.acceleration.resize(D, n);
  const auto interior = savitzkyGolayRows(-half, half, degree);
  const double inv_dt = 1.0 / out.dt_s, inv_dt2 = inv_dt * inv_dt;
  for (Eigen::Index i = 0; i < n; ++i) {
    // Shift the window inwards near the ends; the fit is then evaluated off-centre.
    Eigen::Index first = std::clamp<Eigen::Index>(i - half, 0, n - 1 - 2 * half);
    const bool centred = first == i - half;
    const auto rows = centred ? interior : savitzkyGolayRows(static_cast<int>(first - i), static_cast<int>(first - i + 2 * half), degree);
    const auto window = uniform.middleCols(first, 2 * half + 1);
    out.position.col(i) = window * rows.row(0).transpose();
    out.velocity.col(i) = window * rows.row(1).transpose() * inv_dt;
    out.acceleration.col(i) = window * rows.row(2).transpose() * inv_dt2;
  }
  out.start = out.position.col(0);
  out.goal = out.position.col(n - 1);
  return out;
}

}  // namespace dmp
