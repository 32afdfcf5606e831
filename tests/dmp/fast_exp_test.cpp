// The library's inline exp (basis activations, phase) agrees with std::exp to a few ulp.
#include <catch2/catch.hpp>
#include <cmath>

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
