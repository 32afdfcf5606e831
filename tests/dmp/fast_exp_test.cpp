// The library's inline exp (basis activations, phase) agrees with std::exp to a few ulp.
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "../../lib/dmp/src/fast_exp.hpp"

TEST_CASE("inline exp matches std exp within 2 ulp on the non-positive axis") {
  double worst_ulp = 0;
  for (int i = 0; i <= 200000; ++i) {
    const double x = -700.0 * i / 200000.0 - 1e-3 * (i % 7);
    const double expected = std::exp(x), got = dmp::detail::fastExpNonPositive(x);
    const double ulp = std::nextafter(expected, INFINITY) - expected;
    worst_ulp = std::max(worst_ulp, std::abs(got - expected) / ulp);
  }
  INFO("worst error " << worst_ulp << " ulp");
  CHECK(worst_ulp <= 2.0);
  CHECK(dmp::detail::fastExpNonPositive(0.0) == 1.0);
  CHECK(dmp::detail::fastExpNonPositive(-1000.0) == 0.0);
}

TEST_CASE("batched exp matches std exp within 3 ulp from -708 to 700") {
  // Covers both clones' loop bodies and remainders: odd lengths, and whichever clone this CPU runs.
  std::vector<double> x;
  for (int i = 0; i <= 200001; ++i) x.push_back(-708.0 * i / 200001.0 - 1e-3 * (i % 7 == 0 ? 0 : 1));
  for (int i = 1; i <= 7000; ++i) x.push_back(0.1 * i - 1e-4 * (i % 3));  // leads up to +700
  x.push_back(0.0);
  std::vector<double> y = x;
  dmp::detail::expBatch(y.data(), static_cast<int>(y.size()));
  double worst_ulp = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (x[i] < -708.0) continue;
    const double expected = std::exp(x[i]);
    const double ulp = std::nextafter(expected, INFINITY) - expected;
    worst_ulp = std::max(worst_ulp, std::abs(y[i] - expected) / ulp);
  }
  INFO("worst error " << worst_ulp << " ulp");
  CHECK(worst_ulp <= 3.0);
  CHECK(y.back() == 1.0);
  double tiny[3] = {-709.0, -1e4, -INFINITY};
  dmp::detail::expBatch(tiny, 3);
  for (double t : tiny) CHECK((t >= 0 && t <= 3.4e-308));  // clamped to exp(-708): nothing next to order 1
}
