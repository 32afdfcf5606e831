// Basis functions of the phase: the windowed evaluation equals the full normalized sum.
#include <catch2/catch.hpp>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "dmp/basis.hpp"

namespace {

std::vector<double> fullPhi(const dmp::BasisSpec& basis, double s) {
  // Reference: every basis, exponents shifted by their minimum (same guard against underflow).
  std::vector<double> e(basis.size()), phi(basis.size());
  double min_e = INFINITY, sum = 0;
  for (int i = 0; i < basis.size(); ++i) {
    e[i] = basis.widths(i) * (s - basis.centers(i)) * (s - basis.centers(i));
    min_e = std::min(min_e, e[i]);
  }
  for (int i = 0; i < basis.size(); ++i) sum += phi[i] = std::exp(min_e - e[i]);
  for (double& p : phi) p /= sum;
  return phi;
}

}  // namespace

TEST_CASE("windowed basis evaluation matches the full sum to machine precision") {
  for (int n : {2, 5, 30, 50, 120}) {
    for (double alpha : {1.0, 4.0, 8.0}) {
      const dmp::BasisSpec basis = dmp::makeBasis(n, alpha);
      const dmp::BasisEvaluator evaluator(basis);
      std::vector<double> phi(evaluator.maxWindow());
      for (int k = 0; k <= 2000; ++k) {
        const double s = std::exp(-1.5 * alpha * k / 2000.0);  // past tau too (run-on)
        const auto window = evaluator.evaluate(s, phi.data());
        const auto reference = fullPhi(basis, s);
        double err = 0, sum = 0;
        for (int i = 0; i < n; ++i) {
          const bool inside = i >= window.first && i < window.first + window.count;
          const double value = inside ? phi[i - window.first] : 0.0;
          err = std::max(err, std::abs(value - reference[i]));
          sum += value;
        }
        INFO("n " << n << " alpha " << alpha << " s " << s);
        REQUIRE(err < 1e-15);
        REQUIRE(sum == Approx(1.0).epsilon(1e-14));
      }
    }
  }
}

TEST_CASE("cell search from any hint finds the cell of the binary search") {
  for (int n : {2, 3, 50}) {
    const dmp::BasisEvaluator evaluator(dmp::makeBasis(n, 4.0));
    for (int k = 0; k <= 500; ++k) {
      const double s = k == 500 ? 0.0 : std::exp(-8.0 * k / 500.0);
      const int cell = evaluator.cellOf(s);
      for (int hint = -1; hint <= n; ++hint) REQUIRE(evaluator.cellOf(s, hint) == cell);
      const dmp::BasisWindow w = evaluator.cellWindow(cell);
      REQUIRE((w.first <= cell && cell < w.first + w.count));
    }
  }
}

TEST_CASE("basis centers are evenly spaced in time and widths come from the spacing") {
  const double alpha = 4.0, overlap = 0.5;
  const dmp::BasisSpec basis = dmp::makeBasis(10, alpha, overlap);
  for (int i = 0; i < 10; ++i) CHECK(-std::log(basis.centers(i)) / alpha == Approx(i / 9.0).margin(1e-15));
  for (int i = 0; i + 1 < 10; ++i) {
    const double at_neighbour = std::exp(-basis.widths(i) * std::pow(basis.centers(i + 1) - basis.centers(i), 2));
    CHECK(at_neighbour == Approx(overlap).epsilon(1e-12));
  }
}

TEST_CASE("basis rejects fewer than two functions and bad parameters") {
  CHECK_THROWS_AS(dmp::makeBasis(1, 4.0), std::invalid_argument);
  CHECK_THROWS_AS(dmp::makeBasis(10, 0.0), std::invalid_argument);
  CHECK_THROWS_AS(dmp::makeBasis(10, 4.0, 1.0), std::invalid_argument);
  dmp::BasisSpec bad = dmp::makeBasis(5, 4.0);
  bad.centers(2) = bad.centers(1);
  CHECK_THROWS_AS(dmp::checkBasis(bad), std::invalid_argument);
  bad = dmp::makeBasis(5, 4.0);
  bad.widths(3) = std::nan("");
  CHECK_THROWS_AS(dmp::checkBasis(bad), std::invalid_argument);
}
