// Student-t quantiles against published table values, and the interval's coverage as a property.
#include "tasks/stats.hpp"

#include <catch2/catch.hpp>

#include "common/random.hpp"

TEST_CASE("student t quantiles match published tables") {
  // Two-sided 95 % critical values (e.g. NIST/SEMATECH e-Handbook, table 1.3.6.7.2).
  CHECK(tasks::studentTQuantile(0.975, 1) == Approx(12.7062047).epsilon(1e-7));
  CHECK(tasks::studentTQuantile(0.975, 2) == Approx(4.3026527).epsilon(1e-7));
  CHECK(tasks::studentTQuantile(0.975, 9) == Approx(2.2621572).epsilon(1e-7));
  CHECK(tasks::studentTQuantile(0.975, 30) == Approx(2.0422725).epsilon(1e-7));
  CHECK(tasks::studentTQuantile(0.995, 4) == Approx(4.6040949).epsilon(1e-7));
  CHECK(tasks::studentTQuantile(0.975, 1e7) == Approx(1.9599640).epsilon(1e-6));  // the normal limit
}

TEST_CASE("student t cdf is symmetric and inverts its quantile") {
  for (double dof : {1.0, 2.5, 9.0, 100.0})
    for (double t : {-3.0, -0.4, 0.0, 0.7, 5.0}) {
      CHECK(tasks::studentTCdf(t, dof) + tasks::studentTCdf(-t, dof) == Approx(1.0).epsilon(1e-12));
      const double p = tasks::studentTCdf(t, dof);
      CHECK(tasks::studentTQuantile(p, dof) == Approx(t).margin(1e-9));
    }
}

TEST_CASE("the 95 percent t interval covers the true mean about 95 percent of the time") {
  common::Random rng(7);
  int covered = 0;
  const int repeats = 4000;
  for (int r = 0; r < repeats; ++r) {
    std::vector<double> v(5);
    for (auto& x : v) x = rng.normal(3.0, 2.0);
    const auto i = tasks::meanInterval(v);
    covered += (i.lo <= 3.0 && 3.0 <= i.hi) ? 1 : 0;
  }
  // Binomial sd at p = 0.95, n = 4000 is 0.0034: ±0.012 is 3.5 sd.
  CHECK(double(covered) / repeats == Approx(0.95).margin(0.012));
}

TEST_CASE("a single value has a mean but no interval") {
  const auto i = tasks::meanInterval({4.0});
  CHECK(i.mean == 4.0);
  CHECK(std::isnan(i.lo));
  CHECK(std::isnan(i.hi));
}

TEST_CASE("welch difference interval covers the true difference at its nominal rate") {
  common::Random rng(11);
  int covered = 0;
  const int repeats = 4000;
  for (int r = 0; r < repeats; ++r) {
    std::vector<double> va(6), vb(10);
    for (auto& x : va) x = rng.normal(1.0, 1.0);
    for (auto& x : vb) x = rng.normal(0.0, 3.0);
    const auto i = tasks::differenceInterval(va, vb);
    covered += (i.lo <= 1.0 && 1.0 <= i.hi) ? 1 : 0;
  }
  CHECK(double(covered) / repeats == Approx(0.95).margin(0.015));
  const auto same = tasks::differenceInterval({2, 2, 2}, {1, 1});
  CHECK(same.mean == 1.0);
  CHECK(same.lo == 1.0);
  CHECK(same.hi == 1.0);
}
