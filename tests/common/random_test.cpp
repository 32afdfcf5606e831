// common/random.hpp: known-answer bits (from outside the implementation), the distributions' moments and
// goodness of fit, and the independence of seeds and streams.
#include "common/random.hpp"

#include <algorithm>
#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <vector>

namespace {

// Kolmogorov–Smirnov statistic of `xs` (sorted in place) against `cdf`.
template <class Cdf>
double ksStatistic(std::vector<double>& xs, Cdf cdf) {
  std::sort(xs.begin(), xs.end());
  const double n = static_cast<double>(xs.size());
  double d = 0;
  for (std::size_t i = 0; i < xs.size(); ++i) {
    const double f = cdf(xs[i]);
    d = std::max({d, f - static_cast<double>(i) / n, static_cast<double>(i + 1) / n - f});
  }
  return d;
}

// sqrt(n)·D above 1.95 has probability 0.001 under the null hypothesis.
constexpr double kKsCritical = 1.95;

double chiSquare(const std::vector<long>& counts, double expected) {
  double chi2 = 0;
  for (const long c : counts) chi2 += (c - expected) * (c - expected) / expected;
  return chi2;
}

double normalCdf(double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); }

}  // namespace

TEST_CASE("splitmix64 reproduces its published reference outputs") {
  // The reference sequence for seed 1234567 (Rosetta Code, "Pseudo-random numbers/Splitmix64").
  const std::array<std::uint64_t, 5> expected = {6457827717110365317ULL, 3203168211198807973ULL, 9817491932198370423ULL,
                                                 4593380528125082431ULL, 16408922859458223821ULL};
  common::Random rng(1234567);
  for (std::size_t k = 0; k < expected.size(); ++k) {
    CHECK(rng() == expected[k]);
    CHECK(common::mixSeed(1234567, k) == expected[k]);  // sub-seed k is output k
  }
}

TEST_CASE("uniform and normal draws match an independent implementation bit for bit") {
  // Printed by tests/common/random_reference.py (Python floats, the header's specification).
  const std::array<double, 4> uniform = {0x1.7bae644c5fd6dp-1, 0x1.477f199d93378p-3, 0x1.1d499d5c4c3e6p-2,
                                         0x1.607387fc392b8p-2};
  const std::array<double, 8> normal = {0x1.f8c80e851c08cp-2,  -0x1.6354b5f7dce79p-1, -0x1.47f4af60c7f94p+0,
                                        -0x1.cd98e78b167aep-1, -0x1.342959c9fa344p-1, 0x1.48fe9fcfdf274p-1,
                                        -0x1.8ad8264f1e64dp+0, 0x1.2442e8a5b1229p+0};
  common::Random u(42), g(42);
  for (const double x : uniform) CHECK(u.uniform() == x);
  for (const double x : normal) CHECK(g.normal() == x);
}

TEST_CASE("portableLog is within 2 ulp of the correctly rounded logarithm") {
  const std::array<double, 6> xs = {0.1, 0.5, 0.75, 1e-300, 3.0, 123456.789};
  const std::array<double, 6> reference = {-0x1.26bb1bbb55515p+1, -0x1.62e42fefa39efp-1, -0x1.269621134db92p-2,
                                           -0x1.5963447f87fb5p+9, 0x1.193ea7aad030bp+0,  0x1.77281cad8a844p+3};
  for (std::size_t i = 0; i < xs.size(); ++i) CHECK(common::portableLog(xs[i]) == reference[i]);
  CHECK(common::portableLog(1.0) == 0.0);
  CHECK(common::portableLog(std::numeric_limits<double>::denorm_min()) == Approx(-1074 * std::log(2.0)).epsilon(1e-15));
  common::Random rng(3);
  double worst_ulp = 0;
  for (int i = 0; i < 200000; ++i) {
    const double x = std::ldexp(1.0 + rng.uniform(), static_cast<int>(rng.uniformInt(-1000, 1000)));
    const double exact = std::log(x);  // glibc's log is correctly rounded in practice; 1 ulp either way here
    const double ulp = std::nextafter(std::abs(exact), INFINITY) - std::abs(exact);
    worst_ulp = std::max(worst_ulp, std::abs(common::portableLog(x) - exact) / (exact == 0 ? 1 : ulp));
  }
  CHECK(worst_ulp <= 2.0);
}

TEST_CASE("uniform draws fill [a, b) with the right moments and pass Kolmogorov-Smirnov") {
  common::Random rng(7);
  const int n = 100000;
  std::vector<double> xs(n);
  for (double& x : xs) {
    x = rng.uniform(-2.0, 3.0);
    REQUIRE(x >= -2.0);
    REQUIRE(x < 3.0);
  }
  const double mean = std::accumulate(xs.begin(), xs.end(), 0.0) / n;
  double var = 0;
  for (const double x : xs) var += (x - mean) * (x - mean) / (n - 1);
  CHECK(std::abs(mean - 0.5) < 5 * std::sqrt(25.0 / 12 / n));
  CHECK(var == Approx(25.0 / 12).epsilon(0.02));
  CHECK(std::sqrt(n) * ksStatistic(xs, [](double x) { return (x + 2.0) / 5.0; }) < kKsCritical);
  // The top of the interval is never returned, even where (b − a)·u rounds up to b − a.
  common::Random edge(1);
  const double a = 1.0, b = std::nextafter(1.0, 2.0);
  for (int i = 0; i < 1000; ++i) REQUIRE(edge.uniform(a, b) == a);
}

TEST_CASE("uniformInt is unbiased over its inclusive range (chi-square)") {
  common::Random rng(11);
  std::vector<long> counts(10, 0);
  const int n = 100000;
  for (int i = 0; i < n; ++i) {
    const auto k = rng.uniformInt(-3, 6);
    REQUIRE(k >= -3);
    REQUIRE(k <= 6);
    ++counts[static_cast<std::size_t>(k + 3)];
  }
  CHECK(chiSquare(counts, n / 10.0) < 27.88);  // chi-square, 9 degrees of freedom, p = 0.001
  // A span that is not a power of two and close to 2^63 exercises the rejection: still in range.
  const std::int64_t lo = -(std::int64_t{1} << 62), hi = (std::int64_t{1} << 62) + 12345;
  for (int i = 0; i < 1000; ++i) {
    const auto k = rng.uniformInt(lo, hi);
    REQUIRE((k >= lo && k <= hi));
  }
  CHECK(rng.uniformInt(5, 5) == 5);
  const auto full = rng.uniformInt(std::numeric_limits<std::int64_t>::min(), std::numeric_limits<std::int64_t>::max());
  CHECK(full != rng.uniformInt(std::numeric_limits<std::int64_t>::min(), std::numeric_limits<std::int64_t>::max()));
}

TEST_CASE("normal draws have the normal's moments and pass Kolmogorov-Smirnov") {
  common::Random rng(5);
  const int n = 200000;
  std::vector<double> xs(n);
  for (double& x : xs) x = rng.normal(1.5, 2.0);
  double m1 = 0, m2 = 0, m3 = 0, m4 = 0;
  for (const double x : xs) {
    const double z = (x - 1.5) / 2.0;
    m1 += z / n;
    m2 += z * z / n;
    m3 += z * z * z / n;
    m4 += z * z * z * z / n;
  }
  // Standard errors of the sample moments of N(0, 1): 1, sqrt(2), sqrt(15), sqrt(96) over sqrt(n).
  const double se = 1 / std::sqrt(n);
  CHECK(std::abs(m1) < 5 * se);
  CHECK(std::abs(m2 - 1) < 5 * std::sqrt(2.0) * se);
  CHECK(std::abs(m3) < 5 * std::sqrt(15.0) * se);
  CHECK(std::abs(m4 - 3) < 5 * std::sqrt(96.0) * se);
  CHECK(std::sqrt(n) * ksStatistic(xs, [](double x) { return normalCdf((x - 1.5) / 2.0); }) < kKsCritical);
}

TEST_CASE("unitCircle directions are unit length with uniform angles; inDisk points fill the disk uniformly") {
  common::Random rng(13);
  const int n = 60000;
  std::vector<long> angle_bins(12, 0), radius_bins(10, 0);
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d d = rng.unitCircle();
    REQUIRE(d.norm() == Approx(1.0).epsilon(1e-15));
    const double angle = std::atan2(d.y(), d.x()) + M_PI;  // [0, 2π]
    ++angle_bins[std::min<std::size_t>(11, static_cast<std::size_t>(angle / (2 * M_PI) * 12))];
    const Eigen::Vector2d p = rng.inDisk(0.004);
    REQUIRE(p.norm() < 0.004);
    // Uniform area: (r/R)^2 is uniform in [0, 1).
    ++radius_bins[static_cast<std::size_t>(p.squaredNorm() / (0.004 * 0.004) * 10)];
  }
  CHECK(chiSquare(angle_bins, n / 12.0) < 31.26);   // 11 degrees of freedom, p = 0.001
  CHECK(chiSquare(radius_bins, n / 10.0) < 27.88);  // 9 degrees of freedom
}

TEST_CASE("shuffle draws every permutation equally often and keeps the elements") {
  common::Random rng(17);
  std::vector<long> counts(6, 0);
  const int n = 60000;
  for (int i = 0; i < n; ++i) {
    std::array<int, 3> a = {0, 1, 2};
    rng.shuffle(a.begin(), a.end());
    REQUIRE(std::is_permutation(a.begin(), a.end(), std::array<int, 3>{0, 1, 2}.begin()));
    ++counts[static_cast<std::size_t>(a[0] * 2 + (a[1] > a[2] ? 1 : 0))];
  }
  CHECK(chiSquare(counts, n / 6.0) < 20.52);  // 5 degrees of freedom, p = 0.001
}

TEST_CASE("neighbouring seeds and streams give uncorrelated draws") {
  // Runs use seeds 1, 2, 3... and sub-seeds mixSeed(seed, k) for k = 0, 1, 2...: those must not be related.
  const int n = 20000;
  const auto correlation = [n](common::Random a, common::Random b) {
    double sab = 0, saa = 0, sbb = 0;
    for (int i = 0; i < n; ++i) {
      const double x = a.normal(), y = b.normal();
      sab += x * y;
      saa += x * x;
      sbb += y * y;
    }
    return sab / std::sqrt(saa * sbb);
  };
  const double bound = 4.5 / std::sqrt(n);
  for (std::uint64_t s = 1; s <= 4; ++s) {
    CHECK(std::abs(correlation(common::Random(s), common::Random(s + 1))) < bound);
    CHECK(std::abs(correlation(common::Random(common::mixSeed(s, 0)), common::Random(common::mixSeed(s, 1)))) < bound);
    CHECK(std::abs(correlation(common::Random(common::mixSeed(s, 7)), common::Random(common::mixSeed(s + 1, 7)))) <
          bound);
  }
  // Bitwise: a sub-seed changes about half its 64 bits when the seed or the stream changes by one.
  long flipped = 0;
  const int pairs = 2000;
  for (int i = 0; i < pairs; ++i) {
    const auto a = common::mixSeed(static_cast<std::uint64_t>(i), 3);
    flipped += __builtin_popcountll(a ^ common::mixSeed(static_cast<std::uint64_t>(i) + 1, 3));
    flipped += __builtin_popcountll(a ^ common::mixSeed(static_cast<std::uint64_t>(i), 4));
  }
  CHECK(static_cast<double>(flipped) / (2.0 * pairs) == Approx(32.0).margin(0.5));
}
