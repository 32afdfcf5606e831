// The BLS with update = greville: the paper's incremental step, its limit lambda -> 0, and its gap to ridge.
#include <catch2/catch.hpp>
#include <vector>

#include "bls/broad_learning_system.hpp"
#include "bls_test_data.hpp"
#include "common/random.hpp"
#include "penrose.hpp"

namespace {

bls::Config grevilleConfig(double lambda) {
  bls::Config c;
  c.feature_windows = 1;
  c.nodes_per_window = 7;  // = inputs + 1: the affine feature block has full column rank
  c.enhancement_nodes = 33;
  c.ridge = lambda;
  c.update = bls::UpdateMethod::greville;
  return c;
}

Eigen::MatrixXd minimumNormSolution(const Eigen::MatrixXd& A, const Eigen::MatrixXd& Y) {
  Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod;
  cod.setThreshold(1e-12);
  cod.compute(A);
  return cod.solve(Y);
}

Eigen::MatrixXd ridge(const Eigen::MatrixXd& A, const Eigen::MatrixXd& Y, double lambda) {
  Eigen::MatrixXd M = A.transpose() * A;
  M.diagonal().array() += lambda;
  return M.ldlt().solve(A.transpose() * Y);
}

}  // namespace

TEST_CASE("greville with lambda to zero equals the batch pseudo-inverse solution tall and wide") {
  common::Random rng(31);
  const bls_test::Dataset data = bls_test::nonlinearMap(300, 0.05, rng);
  for (const bool wide : {false, true}) {
    const Eigen::Index n0 = wide ? 12 : 200, n = wide ? 30 : 300;  // k = 40 nodes
    bls::BroadLearningSystem model(grevilleConfig(0.0));  // the limit itself: W0 = A0+ Y0 by COD
    model.fit(data.X.topRows(n0), data.Y.topRows(n0));
    const auto s = model.addSamples(data.X.middleRows(n0, n - n0), data.Y.middleRows(n0, n - n0));
    INFO("wide " << wide);
    CHECK(s.new_directions == (wide ? n - n0 : 0));  // wide: every row is new; tall: none is
    const Eigen::MatrixXd A = model.features(data.X.topRows(n));
    const Eigen::MatrixXd pinv = bls::pseudoInverse(A, 1e-12);
    CHECK(bls_test::relativeError(model.pinvTimesA(), pinv * A) <= 1e-8);  // P = A+ A
    const Eigen::MatrixXd W_pinv = minimumNormSolution(A, data.Y.topRows(n));
    CHECK(bls_test::relativeError(model.weights(), W_pinv) <= 1e-6);
    if (wide) CHECK((A * model.weights() - data.Y.topRows(n)).cwiseAbs().maxCoeff() <= 1e-8);  // interpolates
  }
}

TEST_CASE("greville gap to batch ridge grows with lambda") {
  // Measured in prediction space on the training samples: BLS features are ill conditioned (sigma_min/sigma_max
  // ~ 5e-6 here), so weight-space gaps are dominated by the weakest directions, which predictions barely see.
  common::Random rng(32);
  const bls_test::Dataset data = bls_test::nonlinearMap(300, 0.05, rng);
  std::vector<double> gaps;
  for (const double lambda : {1e-12, 1e-10, 1e-8, 1e-6, 1e-4, 1e-2, 1.0}) {
    bls::BroadLearningSystem model(grevilleConfig(lambda));
    model.fit(data.X.topRows(200), data.Y.topRows(200));
    model.addSamples(data.X.bottomRows(100), data.Y.bottomRows(100));
    const Eigen::MatrixXd A = model.features(data.X);
    const Eigen::MatrixXd W_ridge = ridge(A, data.Y, lambda);
    const double gap = bls_test::relativeError(A * model.weights(), A * W_ridge);
    INFO("lambda " << lambda << " prediction gap " << gap << " weight gap "
                   << bls_test::relativeError(model.weights(), W_ridge));
    CHECK(std::isfinite(gap));
    if (!gaps.empty()) CHECK(gap > gaps.back());
    gaps.push_back(gap);
  }
  CHECK(gaps.front() < 1e-5);
  CHECK(gaps.back() > 1e-2);
}

TEST_CASE("greville new enhancement nodes keep the pseudo-inverse exact") {
  // Greville's accuracy degrades with kappa(A)^2, and BLS enhancement nodes at shrink 0.8 are nearly collinear;
  // a small widening (22 -> 30 nodes) keeps kappa ~1e4 so the check is about the algebra.
  common::Random rng(33);
  const bls_test::Dataset data = bls_test::nonlinearMap(120, 0.05, rng);
  bls::Config config = grevilleConfig(0.0);
  config.enhancement_nodes = 15;
  config.keep_samples = true;
  bls::BroadLearningSystem model(config);
  model.fit(data.X.topRows(100), data.Y.topRows(100));
  model.addSamples(data.X.bottomRows(20), data.Y.bottomRows(20));
  const auto s = model.addEnhancementNodes(8);
  CHECK(s.nodes == 30);
  CHECK(s.new_directions == 8);
  const Eigen::MatrixXd A = model.features(data.X);
  const Eigen::MatrixXd pinv = bls::pseudoInverse(A, 1e-12);
  INFO("kappa " << [&] { Eigen::JacobiSVD<Eigen::MatrixXd> svd(A); return svd.singularValues()(0) / svd.singularValues().tail(1)(0); }()
       << " projector gap " << bls_test::relativeError(model.pinvTimesA(), pinv * A));
  CHECK(bls_test::relativeError(model.pinvTimesA(), pinv * A) <= 1e-7);
  CHECK(bls_test::relativeError(model.pinvGram(), pinv * pinv.transpose()) <= 1e-6);
  CHECK(bls_test::relativeError(model.weights(), minimumNormSolution(A, data.Y)) <= 1e-6);
}

TEST_CASE("duplicated new samples keep both update methods finite and the pseudo-inverse exact") {
  // The peg-ring labels repeat: the same wrench can come back with a different correction.
  common::Random rng(34);
  const bls_test::Dataset data = bls_test::nonlinearMap(40, 0.05, rng);
  for (const auto update : {bls::UpdateMethod::greville, bls::UpdateMethod::recursive_ridge}) {
    bls::Config config = grevilleConfig(1e-2);
    config.update = update;
    bls::BroadLearningSystem model(config);
    model.fit(data.X.topRows(10), data.Y.topRows(10));
    Eigen::MatrixXd X(6, 6), Y(6, 2);
    X << data.X.row(3), data.X.row(3), data.X.row(20), data.X.row(20), data.X.row(3), data.X.row(21);
    Y << data.Y.row(3), -data.Y.row(3), data.Y.row(20), data.Y.row(20), data.Y.row(25), data.Y.row(21);
    for (Eigen::Index i = 0; i < X.rows(); ++i) model.addSamples(X.row(i), Y.row(i));
    model.addSamples(X, Y);  // and the same rows again as one chunk
    INFO("update " << bls::toString(update));
    CHECK(model.weights().allFinite());
    CHECK(model.predict(data.X).allFinite());
    Eigen::MatrixXd Xall(22, 6), Yall(22, 2);
    Xall << data.X.topRows(10), X, X;
    Yall << data.Y.topRows(10), Y, Y;
    const Eigen::MatrixXd A = model.features(Xall);
    if (update == bls::UpdateMethod::greville) {
      CHECK(model.pinvGram().allFinite());
      const Eigen::MatrixXd pinv = bls::pseudoInverse(A, 1e-12);
      CHECK(bls_test::relativeError(model.pinvTimesA(), pinv * A) <= 1e-8);
    } else {
      CHECK(bls_test::relativeError(model.weights(), ridge(A, Yall, 1e-2)) <= 1e-9);
    }
  }
}
