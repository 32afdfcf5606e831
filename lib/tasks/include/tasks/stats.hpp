#pragma once
// Confidence intervals across seeds. Method: Student's t-interval on the per-seed values (each seed is one
// independent run, so the seeds are the sample), and Welch's t-interval for a difference of two means.
// No resampling, hence no RNG: the same values give the same interval on every machine.
#include <vector>

namespace tasks {

/// Regularized incomplete beta function I_x(a, b) (continued fraction, Lentz's method), a, b > 0, x in [0, 1].
double regularizedIncompleteBeta(double a, double b, double x);

/// CDF of Student's t distribution with `dof` > 0 degrees of freedom.
double studentTCdf(double t, double dof);

/// The p-quantile (0 < p < 1) of Student's t with `dof` > 0, by bisection on the CDF to ~1e-12.
double studentTQuantile(double p, double dof);

struct Interval {
  double mean = 0;
  double lo = 0;  ///< NaN when n < 2 (no spread to estimate)
  double hi = 0;
  int n = 0;
  double halfWidth() const { return (hi - lo) / 2; }
};

/// Mean and the two-sided `confidence` t-interval of the mean of `values` (n - 1 degrees of freedom).
Interval meanInterval(const std::vector<double>& values, double confidence = 0.95);

/// Mean of a − mean of b, with Welch's two-sided interval (Welch–Satterthwaite degrees of freedom).
/// If both samples have zero variance the interval collapses onto the difference.
Interval differenceInterval(const std::vector<double>& a, const std::vector<double>& b, double confidence = 0.95);

}  // namespace tasks
