// Config::standardize_inputs: with it (the default) a model does not care about the units of its
// inputs; without it the inputs go into the feature mapping as given.
#include <catch2/catch.hpp>

#include "bls/broad_learning_system.hpp"
#include "bls_test_data.hpp"
#include "common/random.hpp"

namespace {

Eigen::MatrixXd fitAndPredict(const bls::Config& config, const Eigen::MatrixXd& X, const Eigen::MatrixXd& Y,
                              const Eigen::MatrixXd& query) {
  bls::BroadLearningSystem model(config);
  model.fit(X, Y);
  return model.predict(query);
}

// x_j -> a_j x_j + b_j: N instead of kN, a sensor offset.
Eigen::MatrixXd affine(const Eigen::MatrixXd& X, const Eigen::RowVectorXd& a, const Eigen::RowVectorXd& b) {
  return (X.array().rowwise() * a.array()).rowwise() + b.array();
}

}  // namespace

TEST_CASE("standardized inputs make predictions invariant to each input's unit and offset") {
  common::Random rng(61);
  const bls_test::Dataset train = bls_test::nonlinearMap(300, 0.05, rng);
  const bls_test::Dataset query = bls_test::nonlinearMap(200, 0.0, rng);
  Eigen::RowVectorXd a(6), b(6);
  a << 1e-3, 1e-3, 1e3, 50.0, 0.02, 7.0;
  b << 5.0, -300.0, 0.1, 2.0, -1e4, 0.0;
  bls::Config config;
  config.ridge = 1e-3;
  const Eigen::MatrixXd raw = fitAndPredict(config, train.X, train.Y, query.X);
  const Eigen::MatrixXd rescaled = fitAndPredict(config, affine(train.X, a, b), train.Y, affine(query.X, a, b));
  const double spread = (raw.rowwise() - raw.colwise().mean()).norm();
  INFO("difference " << (raw - rescaled).norm() << " against a prediction spread of " << spread);
  CHECK((raw - rescaled).norm() <= 1e-8 * spread);

  config.standardize_inputs = false;
  const Eigen::MatrixXd unscaled = fitAndPredict(config, affine(train.X, a, b), train.Y, affine(query.X, a, b));
  // Without standardization the same data in other units is a different regression problem.
  CHECK((raw - unscaled).norm() > 0.1 * spread);
}

TEST_CASE("without standardization the model equals a standardized one fed pre-standardized inputs") {
  common::Random rng(62);
  const bls_test::Dataset train = bls_test::nonlinearMap(300, 0.05, rng);
  const bls_test::Dataset query = bls_test::nonlinearMap(200, 0.0, rng);
  const bls::ZScore z = bls::ZScore::fit(train.X);
  const auto standardized = [&](const Eigen::MatrixXd& X) {
    return Eigen::MatrixXd((X.rowwise() - z.mean).array().rowwise() / z.scale.array());
  };
  bls::Config on;
  on.ridge = 1e-3;
  bls::Config off = on;
  off.standardize_inputs = false;
  bls::BroadLearningSystem model(off);
  model.fit(standardized(train.X), train.Y);
  // Its stored normalizer is the identity...
  CHECK(model.normalizer().mean.isZero(0.0));
  CHECK(model.normalizer().scale.isOnes(0.0));
  const Eigen::MatrixXd expected = fitAndPredict(on, train.X, train.Y, query.X);
  const Eigen::MatrixXd got = model.predict(standardized(query.X));
  const double spread = (expected.rowwise() - expected.colwise().mean()).norm();
  // ...so the two differ only by the rounding of standardizing twice.
  CHECK((expected - got).norm() <= 1e-8 * spread);
}

TEST_CASE("standardize_inputs is read from and written to JSON") {
  const common::Json doc = common::Json::parse(R"({"standardize_inputs": false})");
  const bls::Config c = bls::configFromJson(common::JsonReader(doc, "test.json"));
  CHECK_FALSE(c.standardize_inputs);
  CHECK(bls::configToJson(c).at("standardize_inputs") == false);
  CHECK(bls::Config{}.standardize_inputs);
  const common::Json bad = common::Json::parse(R"({"standardize_inputs": 1})");
  CHECK_THROWS_AS(bls::configFromJson(common::JsonReader(bad, "test.json")), common::InputError);
}
