// The rollout's forcing evaluator (window, batched exp, M W folded in, AVX2 clone) equals the plain
// sum of eq. 4-5 and 13 written out in the test, and its shortcuts (pairs, cell hints) change nothing.
#include "dmp/forcing_evaluator.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "common/random.hpp"
#include "reference_forcing.hpp"

namespace {

struct Case {
  dmp::BasisSpec basis;
  Eigen::MatrixXd weights, transform;
};

Case randomCase(int basis_count, double alpha, int dimension, common::Random& rng) {
  Case c;
  c.basis = dmp::makeBasis(basis_count, alpha);
  c.weights = Eigen::MatrixXd::NullaryExpr(dimension, basis_count, [&] { return 50.0 * rng.normal(0.0, 1.0); });
  c.transform = Eigen::MatrixXd::NullaryExpr(dimension, dimension, [&] { return rng.normal(0.0, 1.0); });
  return c;
}

// Phases over one tau and on into run-on (s below the last center), plus the ends.
std::vector<double> phases(double alpha) {
  std::vector<double> s{1.0, 0.0, 1e-300};
  for (int k = 0; k <= 3000; ++k) s.push_back(std::exp(-3.0 * alpha * k / 3000.0));
  return s;
}

}  // namespace

TEST_CASE("forcing evaluator equals the full sum of eq 4 and 5 under the transform of eq 13") {
  common::Random rng(5);
  double worst = 0;
  for (int basis_count : {2, 3, 5, 30, 50, 120}) {
    for (int dimension : {1, 2, 3, 4, 7}) {
      const Case c = randomCase(basis_count, 4.0, dimension, rng);
      dmp::ForcingEvaluator evaluator(c.basis, c.weights, c.transform);
      Eigen::VectorXd out(dimension);
      for (double s : phases(4.0)) {
        evaluator.evaluate(s, out.data());
        const Eigen::VectorXd expected = dmp_test::referenceForcing(c.basis, c.weights, c.transform, s);
        const double scale = dmp_test::forcingScale(c.weights, c.transform, s);
        const double error = scale > 0 ? (out - expected).norm() / scale : out.norm();
        worst = std::max(worst, error);
        INFO("N " << basis_count << " D " << dimension << " s " << s);
        REQUIRE(error <= 1e-12);
      }
    }
  }
  INFO("worst error relative to s max|M w|: " << worst);
  CHECK(worst < 1e-14);
}

TEST_CASE("forcing evaluator stays finite and exact for a basis file with very uneven widths") {
  // Widths from 1 to 1e6: near s = 0 some exponents fall far below the cell owner's (exp(+600) and
  // more would overflow), so those cells shift by the window's minimum instead.
  common::Random rng(3);
  for (int trial = 0; trial < 20; ++trial) {
    Case c = randomCase(12, 4.0, 3, rng);
    for (int i = 0; i < 12; ++i) c.basis.widths(i) = std::pow(10.0, rng.uniform(0.0, 6.0));
    dmp::ForcingEvaluator evaluator(c.basis, c.weights, c.transform);
    Eigen::VectorXd out(3);
    for (double s : phases(4.0)) {
      evaluator.evaluate(s, out.data());
      const Eigen::VectorXd expected = dmp_test::referenceForcing(c.basis, c.weights, c.transform, s);
      const double scale = dmp_test::forcingScale(c.weights, c.transform, s);
      INFO("trial " << trial << " s " << s);
      REQUIRE(out.allFinite());
      REQUIRE((out - expected).norm() <= 1e-12 * scale + 1e-300);
    }
  }
}

TEST_CASE("forcing evaluator gives the same bits for pairs and singles in any order") {
  common::Random rng(9);
  const Case c = randomCase(50, 4.0, 3, rng);
  dmp::ForcingEvaluator walking(c.basis, c.weights, c.transform);
  double a[3], b[3], fresh_a[3], fresh_b[3];
  for (int k = 0; k < 2000; ++k) {
    // Near pairs (an RK4 step: same cell) and far jumps (different cells, stale hint).
    const double s1 = k % 3 == 0 ? rng.uniform(0.0, 1.0) : std::exp(-4.0 * k / 2000.0);
    const double s2 = k % 5 == 0 ? rng.uniform(0.0, 1.0) : s1 * std::exp(-2e-3);
    walking.evaluate(s1, a, s2, b);
    dmp::ForcingEvaluator fresh(c.basis, c.weights, c.transform);
    fresh.evaluate(s1, fresh_a);
    fresh.evaluate(s2, fresh_b);
    for (int r = 0; r < 3; ++r) {
      REQUIRE(a[r] == fresh_a[r]);
      REQUIRE(b[r] == fresh_b[r]);
    }
  }
}

TEST_CASE("forcing evaluator rejects weights and transforms of the wrong shape") {
  const dmp::BasisSpec basis = dmp::makeBasis(10, 4.0);
  CHECK_THROWS_AS(dmp::ForcingEvaluator(basis, Eigen::MatrixXd::Zero(3, 9), Eigen::MatrixXd::Identity(3, 3)),
                  std::invalid_argument);
  CHECK_THROWS_AS(dmp::ForcingEvaluator(basis, Eigen::MatrixXd::Zero(3, 10), Eigen::MatrixXd::Identity(2, 2)),
                  std::invalid_argument);
}
