#include "tasks/stats.hpp"

#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace tasks {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Continued fraction of I_x(a, b) (Numerical Recipes' betacf), modified Lentz.
double betaContinuedFraction(double a, double b, double x) {
  constexpr double tiny = 1e-300;
  const double qab = a + b, qap = a + 1, qam = a - 1;
  double c = 1, d = 1 - qab * x / qap;
  if (std::abs(d) < tiny) d = tiny;
  d = 1 / d;
  double h = d;
  for (int m = 1; m <= 500; ++m) {
    const int m2 = 2 * m;
    double aa = m * (b - m) * x / ((qam + m2) * (a + m2));
    d = 1 + aa * d;
    if (std::abs(d) < tiny) d = tiny;
    c = 1 + aa / c;
    if (std::abs(c) < tiny) c = tiny;
    d = 1 / d;
    h *= d * c;
    aa = -(a + m) * (qab + m) * x / ((a + m2) * (qap + m2));
    d = 1 + aa * d;
    if (std::abs(d) < tiny) d = tiny;
    c = 1 + aa / c;
    if (std::abs(c) < tiny) c = tiny;
    d = 1 / d;
    const double del = d * c;
    h *= del;
    if (std::abs(del - 1) < 1e-15) break;
  }
  return h;
}

double variance(const std::vector<double>& v, double mean) {
  double s = 0;
  for (double x : v) s += (x - mean) * (x - mean);
  return s / static_cast<double>(v.size() - 1);
}

double mean(const std::vector<double>& v) {
  return std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}

}  // namespace

double regularizedIncompleteBeta(double a, double b, double x) {
  if (!(a > 0) || !(b > 0) || !(x >= 0 && x <= 1)) throw std::invalid_argument("incomplete beta: bad arguments");
  if (x == 0 || x == 1) return x;
  const double log_front = std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) + a * std::log(x) + b * std::log1p(-x);
  const double front = std::exp(log_front);
  // The continued fraction converges fast for x < (a + 1) / (a + b + 2); use the symmetry otherwise.
  if (x < (a + 1) / (a + b + 2)) return front * betaContinuedFraction(a, b, x) / a;
  return 1 - front * betaContinuedFraction(b, a, 1 - x) / b;
}

double studentTCdf(double t, double dof) {
  if (!(dof > 0)) throw std::invalid_argument("student t: dof must be > 0");
  const double x = dof / (dof + t * t);
  const double tail = 0.5 * regularizedIncompleteBeta(dof / 2, 0.5, x);
  return t >= 0 ? 1 - tail : tail;
}

double studentTQuantile(double p, double dof) {
  if (!(p > 0 && p < 1)) throw std::invalid_argument("student t quantile: p must be in (0, 1)");
  if (p < 0.5) return -studentTQuantile(1 - p, dof);
  double lo = 0, hi = 1;
  while (studentTCdf(hi, dof) < p) hi *= 2;  // t_{0.9999,1} ~ 3183: a few doublings
  for (int i = 0; i < 200 && hi - lo > 1e-13 * std::max(1.0, hi); ++i) {
    const double mid = (lo + hi) / 2;
    (studentTCdf(mid, dof) < p ? lo : hi) = mid;
  }
  return (lo + hi) / 2;
}

Interval meanInterval(const std::vector<double>& values, double confidence) {
  Interval r;
  r.n = static_cast<int>(values.size());
  if (values.empty()) return {kNaN, kNaN, kNaN, 0};
  r.mean = mean(values);
  if (r.n < 2) {
    r.lo = r.hi = kNaN;
    return r;
  }
  const double se = std::sqrt(variance(values, r.mean) / r.n);
  const double t = studentTQuantile(0.5 + confidence / 2, r.n - 1);
  r.lo = r.mean - t * se;
  r.hi = r.mean + t * se;
  return r;
}

Interval differenceInterval(const std::vector<double>& a, const std::vector<double>& b, double confidence) {
  Interval r;
  r.n = static_cast<int>(std::min(a.size(), b.size()));
  if (a.empty() || b.empty()) return {kNaN, kNaN, kNaN, 0};
  const double ma = mean(a), mb = mean(b);
  r.mean = ma - mb;
  if (a.size() < 2 || b.size() < 2) {
    r.lo = r.hi = kNaN;
    return r;
  }
  const double va = variance(a, ma) / static_cast<double>(a.size());
  const double vb = variance(b, mb) / static_cast<double>(b.size());
  if (va + vb == 0) {  // exact: both samples constant
    r.lo = r.hi = r.mean;
    return r;
  }
  const double dof = (va + vb) * (va + vb) /
                     (va * va / static_cast<double>(a.size() - 1) + vb * vb / static_cast<double>(b.size() - 1));
  const double t = studentTQuantile(0.5 + confidence / 2, dof);
  const double se = std::sqrt(va + vb);
  r.lo = r.mean - t * se;
  r.hi = r.mean + t * se;
  return r;
}

}  // namespace tasks
