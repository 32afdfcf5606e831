#include "dmp/min_jerk.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <stdexcept>

namespace dmp {
namespace {

// d^m/du^m of u^q at u, for the local polynomial sum_q a_q u^q on a segment of local time u.
double derivativeOfPower(int q, int m, double u) {
  if (m > q) return 0;
  double factor = 1;
  for (int i = 0; i < m; ++i) factor *= q - i;
  double power = 1;
  for (int i = 0; i < q - m; ++i) power *= u;
  return factor * power;
}

}  // namespace

Eigen::MatrixXd minimumJerk(const Eigen::VectorXd& knot_times_s, const Eigen::MatrixXd& knots,
                            const Eigen::VectorXd& sample_times_s) {
  const Eigen::Index K = knot_times_s.size();
  if (K < 2 || knots.cols() != K) throw std::invalid_argument("minimumJerk needs >= 2 knots with one time each");
  for (Eigen::Index i = 1; i < K; ++i)
    if (!(knot_times_s(i) > knot_times_s(i - 1))) throw std::invalid_argument("knot times must increase");
  const Eigen::Index S = K - 1, n = 6 * S;
  // Unknowns: per segment, coefficients of u^0..u^5 in local time u = t - t_start (seconds).
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n, n);
  Eigen::MatrixXd b = Eigen::MatrixXd::Zero(n, knots.rows());
  Eigen::Index row = 0;
  for (Eigen::Index s = 0; s < S; ++s) {
    const double T = knot_times_s(s + 1) - knot_times_s(s);
    for (int q = 0; q < 6; ++q) {
      A(row, 6 * s + q) = derivativeOfPower(q, 0, 0.0);
      A(row + 1, 6 * s + q) = derivativeOfPower(q, 0, T);
    }
    b.row(row) = knots.col(s).transpose();
    b.row(row + 1) = knots.col(s + 1).transpose();
    row += 2;
    if (s + 1 < S) {  // continuity of derivatives 1..4 with the next segment
      for (int m = 1; m <= 4; ++m, ++row)
        for (int q = 0; q < 6; ++q) {
          A(row, 6 * s + q) = derivativeOfPower(q, m, T);
          A(row, 6 * (s + 1) + q) = -derivativeOfPower(q, m, 0.0);
        }
    }
  }
  const double T_last = knot_times_s(K - 1) - knot_times_s(K - 2);
  for (int m = 1; m <= 2; ++m, row += 2)
    for (int q = 0; q < 6; ++q) {
      A(row, q) = derivativeOfPower(q, m, 0.0);                            // at rest at the start
      A(row + 1, 6 * (S - 1) + q) = derivativeOfPower(q, m, T_last);      // and at the end
    }
  const Eigen::MatrixXd coefficients = A.fullPivLu().solve(b);
  Eigen::MatrixXd out(knots.rows(), sample_times_s.size());
  for (Eigen::Index i = 0; i < sample_times_s.size(); ++i) {
    const double t = std::clamp(sample_times_s(i), knot_times_s(0), knot_times_s(K - 1));
    Eigen::Index s = 0;
    while (s + 1 < S && t > knot_times_s(s + 1)) ++s;
    const double u = t - knot_times_s(s);
    Eigen::VectorXd x = Eigen::VectorXd::Zero(knots.rows());
    double power = 1;
    for (int q = 0; q < 6; ++q, power *= u) x += power * coefficients.row(6 * s + q).transpose();
    out.col(i) = x;
  }
  return out;
}

}  // namespace dmp
