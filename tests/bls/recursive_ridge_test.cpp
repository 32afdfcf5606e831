// The recursive ridge (block RLS) update against a batch ridge solve of all the data.
#include "bls/recursive_ridge.hpp"

#include <algorithm>
#include <array>
#include <catch2/catch.hpp>
#include <limits>

#include "bls/broad_learning_system.hpp"
#include "bls_test_data.hpp"
#include "common/random.hpp"

namespace {

// Batch ridge through the normal equations with an LDLT, independent of the code under test.
Eigen::MatrixXd referenceRidge(const Eigen::MatrixXd& A, const Eigen::MatrixXd& Y, double lambda) {
  Eigen::MatrixXd M = A.transpose() * A;
  M.diagonal().array() += lambda;
  return M.ldlt().solve(A.transpose() * Y);
}

}  // namespace

TEST_CASE("recursive ridge after chunks 1 7 100 in every order equals batch ridge") {
  // A Gaussian A (N0 = 200 x k = 60) is well conditioned, so a 1e-9 agreement tests the algebra, not the data.
  for (const double lambda : {1e-8, 1e-2}) {
    for (const bool wide_start : {false, true}) {
      common::Random rng(11);
      const Eigen::Index k = 60, n0 = wide_start ? 20 : 200;
      const Eigen::MatrixXd A = bls_test::gaussian(n0 + 108, k, rng);
      const Eigen::MatrixXd Y = bls_test::gaussian(n0 + 108, 2, rng);
      std::array<int, 3> sizes{1, 7, 100};
      std::sort(sizes.begin(), sizes.end());
      do {
        const Eigen::MatrixXd A0 = A.topRows(n0);
        Eigen::MatrixXd W = referenceRidge(A0, Y.topRows(n0), lambda);
        bls::RecursiveRidge rr(bls::ridgeInverseGram(A0, lambda));
        Eigen::Index at = n0;
        for (const int r : sizes) {
          rr.appendRows(A.middleRows(at, r), Y.middleRows(at, r), W);
          at += r;
        }
        INFO("lambda " << lambda << " wide start " << wide_start << " order " << sizes[0] << "," << sizes[1] << ","
                       << sizes[2]);
        const Eigen::MatrixXd W_batch = referenceRidge(A, Y, lambda);
        Eigen::MatrixXd M = A.transpose() * A;
        M.diagonal().array() += lambda;
        const Eigen::MatrixXd P_batch = M.ldlt().solve(Eigen::MatrixXd::Identity(k, k));
        // A wide start with a tiny lambda is the one regime where P = M^-1 itself is a poor state: it holds
        // 1/lambda = 1e8 on the initial null space, and the updates that remove it cancel with absolute error
        // ~eps |A0|^2 / lambda relative to the final P. Everywhere else the 1e-9 target holds outright.
        const double sigma_max = A0.operatorNorm();
        const double bound = wide_start && lambda < 1e-4
                                 ? 10.0 * std::numeric_limits<double>::epsilon() * sigma_max * sigma_max / lambda
                                 : 1e-9;
        CHECK(bls_test::relativeError(W, W_batch) <= bound);
        CHECK(bls_test::relativeError(rr.inverseGram(), P_batch) <= bound);
      } while (std::next_permutation(sizes.begin(), sizes.end()));
    }
  }
}

TEST_CASE("recursive ridge BLS addSamples equals a batch ridge refit on the stored features") {
  common::Random rng(5);
  const bls_test::Dataset data = bls_test::nonlinearMap(320, 0.05, rng);
  for (const double lambda : {1e-8, 1e-2}) {
    bls::Config config;
    config.feature_windows = 4;
    config.nodes_per_window = 5;
    config.enhancement_nodes = 40;
    config.ridge = lambda;
    bls::BroadLearningSystem model(config);
    model.fit(data.X.topRows(212), data.Y.topRows(212));
    Eigen::Index at = 212;
    for (const int r : {7, 1, 100}) {
      model.addSamples(data.X.middleRows(at, r), data.Y.middleRows(at, r));
      at += r;
    }
    REQUIRE(model.samples() == 320);
    const Eigen::MatrixXd A = model.features(data.X);
    const Eigen::MatrixXd W_batch = referenceRidge(A, data.Y, lambda);
    // BLS features are nearly collinear by design (linear feature nodes span only inputs + 1 directions, tanh
    // at shrink 0.8 is nearly linear): kappa(A^T A + lambda I) bounds any double-precision solve's accuracy.
    Eigen::MatrixXd M = A.transpose() * A;
    M.diagonal().array() += lambda;
    const Eigen::VectorXd ev = M.selfadjointView<Eigen::Lower>().eigenvalues();
    const double kappa = ev.maxCoeff() / ev.minCoeff();
    INFO("lambda " << lambda << " kappa " << kappa);
    const double bound = std::max(1e-9, 1e-16 * kappa * 10.0);
    if (lambda >= 1e-2) REQUIRE(bound == 1e-9);  // the practical regime meets the 1e-9 target outright
    CHECK(bls_test::relativeError(model.weights(), W_batch) <= bound);
    CHECK(bls_test::relativeError(A * model.weights(), A * W_batch) <= bound);
  }
}

TEST_CASE("recursive ridge new enhancement nodes equal a batch ridge on the widened features") {
  common::Random rng(6);
  const bls_test::Dataset data = bls_test::nonlinearMap(150, 0.05, rng);
  bls::Config config;
  config.feature_windows = 3;
  config.nodes_per_window = 5;
  config.enhancement_nodes = 30;
  config.ridge = 1e-2;
  config.keep_samples = true;
  bls::BroadLearningSystem model(config);
  model.fit(data.X.topRows(100), data.Y.topRows(100));
  model.addSamples(data.X.bottomRows(50), data.Y.bottomRows(50));
  const auto summary = model.addEnhancementNodes(25);
  CHECK(summary.nodes == 15 + 30 + 25);
  model.addSamples(data.X.topRows(3), data.Y.topRows(3));  // the state stays consistent after widening
  Eigen::MatrixXd X(153, 6), Y(153, 2);
  X << data.X, data.X.topRows(3);
  Y << data.Y, data.Y.topRows(3);
  const Eigen::MatrixXd A = model.features(X);
  REQUIRE(A.cols() == 70);
  const Eigen::MatrixXd W_batch = referenceRidge(A, Y, config.ridge);
  Eigen::MatrixXd Mk = A.transpose() * A;
  Mk.diagonal().array() += config.ridge;
  const Eigen::VectorXd ev = Mk.selfadjointView<Eigen::Lower>().eigenvalues();
  INFO("kappa " << ev.maxCoeff() / ev.minCoeff());
  CHECK(bls_test::relativeError(model.weights(), W_batch) <= 1e-9);
  Eigen::MatrixXd M = A.transpose() * A;
  M.diagonal().array() += config.ridge;
  CHECK(bls_test::relativeError(model.inverseGram(), M.ldlt().solve(Eigen::MatrixXd::Identity(70, 70))) <= 1e-8);
}
