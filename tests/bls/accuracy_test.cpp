// Learning a known nonlinear 6 -> 2 map with noisy targets, and keeping the accuracy over long online learning.
#include <catch2/catch.hpp>

#include "bls/broad_learning_system.hpp"
#include "bls_test_data.hpp"
#include "common/random.hpp"

TEST_CASE("BLS learns a nonlinear 6 to 2 map and keeps it over 2000 one-sample updates") {
  common::Random rng(51);
  const bls_test::Dataset test = bls_test::nonlinearMap(1000, 0.0, rng);  // noise-free truth
  const bls_test::Dataset train = bls_test::nonlinearMap(2500, 0.05, rng);
  for (const auto update : {bls::UpdateMethod::recursive_ridge, bls::UpdateMethod::greville}) {
    bls::Config config;  // defaults, except a ridge suited to 500 samples
    config.ridge = 1e-3;
    config.update = update;
    bls::BroadLearningSystem model(config);
    const auto fit = model.fit(train.X.topRows(500), train.Y.topRows(500));
    CHECK_FALSE(fit.wide);
    const double initial = bls_test::normalizedRmse(model.predict(test.X), test.Y);
    INFO("update " << bls::toString(update) << " initial normalized RMSE " << initial);
    // Stated accuracy: within 25 % of each output's standard deviation after 500 noisy samples.
    CHECK(initial < 0.25);
    for (Eigen::Index i = 500; i < 2500; ++i) model.addSamples(train.X.row(i), train.Y.row(i));
    const Eigen::MatrixXd after = model.predict(test.X);
    REQUIRE(after.allFinite());
    const double final_error = bls_test::normalizedRmse(after, test.Y);
    INFO("after 2000 updates " << final_error);
    CHECK(final_error < initial);  // more data with the same nodes can only help a consistent learner
    CHECK(final_error < 0.25);
  }
}

TEST_CASE("BLS from a few samples in the wide case beats the mean and improves online") {
  // The peg-ring regime: 12 initial samples, 310 nodes, then one sample at a time.
  common::Random rng(52);
  const bls_test::Dataset test = bls_test::nonlinearMap(1000, 0.0, rng);
  const bls_test::Dataset train = bls_test::nonlinearMap(312, 0.05, rng);
  bls::BroadLearningSystem model{bls::Config{}};
  const auto fit = model.fit(train.X.topRows(12), train.Y.topRows(12));
  CHECK(fit.wide);
  const double initial = bls_test::normalizedRmse(model.predict(test.X), test.Y);
  INFO("12 samples " << initial);
  CHECK(initial < 0.6);
  for (Eigen::Index i = 12; i < 312; ++i) model.addSamples(train.X.row(i), train.Y.row(i));
  const double later = bls_test::normalizedRmse(model.predict(test.X), test.Y);
  INFO("312 samples " << later);
  CHECK(later < 0.3);
}
