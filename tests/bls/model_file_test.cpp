// Reproducibility of a BLS model: the stored parameters reproduce the training-time A exactly, the seed alone
// determines the model, and save/load round-trips predictions and further learning bit for bit.
#include <catch2/catch.hpp>

#include "bls/broad_learning_system.hpp"
#include "bls_test_data.hpp"
#include "common/input_error.hpp"
#include "common/random.hpp"
#include "support/temp_dir.hpp"

namespace {

bls::Config smallConfig(bls::UpdateMethod update) {
  bls::Config c;
  c.feature_windows = 3;
  c.nodes_per_window = 4;
  c.enhancement_nodes = 20;
  c.update = update;
  c.keep_samples = true;
  return c;
}

}  // namespace

TEST_CASE("the training-time A is reproduced exactly from the stored model") {
  common::Random rng(41);
  const bls_test::Dataset data = bls_test::nonlinearMap(60, 0.05, rng);
  bls::BroadLearningSystem model(smallConfig(bls::UpdateMethod::greville));
  model.fit(data.X.topRows(40), data.Y.topRows(40));
  model.addSamples(data.X.middleRows(40, 1), data.Y.middleRows(40, 1));
  model.addSamples(data.X.bottomRows(19), data.Y.bottomRows(19));
  model.addEnhancementNodes(5);
  // The samples that learning used (rows added in chunks of 40, 1, 19, columns added later) are kept as given,
  // and the learner state reloads bit for bit.
  CHECK(model.sampleInputs() == data.X);
  CHECK(model.samples() == 60);
  test_support::TempDir dir;
  model.save(dir.file("m.json"));
  const auto loaded = bls::BroadLearningSystem::load(dir.file("m.json"));
  CHECK(loaded.sampleInputs() == data.X);
  CHECK(loaded.pinvTimesA() == model.pinvTimesA());
  CHECK(loaded.pinvGram() == model.pinvGram());
  // A single sample's features do not depend on the batch it is evaluated in.
  CHECK(model.features(data.X.row(7)) == model.features(data.X).row(7));
}

TEST_CASE("the same seed gives the same model and another seed another") {
  common::Random rng(42);
  const bls_test::Dataset data = bls_test::nonlinearMap(30, 0.05, rng);
  const auto fitted = [&](std::uint64_t seed) {
    bls::Config c = smallConfig(bls::UpdateMethod::recursive_ridge);
    c.seed = seed;
    bls::BroadLearningSystem m(c);
    m.fit(data.X, data.Y);
    m.addEnhancementNodes(3);
    return m;
  };
  const auto a = fitted(7), b = fitted(7), c = fitted(8);
  CHECK(a.toJson() == b.toJson());
  CHECK(a.predict(data.X) == b.predict(data.X));
  CHECK(a.featureWindows()[0].weights_t != c.featureWindows()[0].weights_t);
  CHECK(a.enhancementGroups()[1].weights_t != c.enhancementGroups()[1].weights_t);
}

TEST_CASE("save and load round-trip predictions and further learning bit for bit") {
  common::Random rng(43);
  const bls_test::Dataset data = bls_test::nonlinearMap(80, 0.05, rng);
  for (const auto update : {bls::UpdateMethod::greville, bls::UpdateMethod::recursive_ridge}) {
    bls::BroadLearningSystem model(smallConfig(update));
    model.fit(data.X.topRows(12), data.Y.topRows(12));
    model.addSamples(data.X.middleRows(12, 30), data.Y.middleRows(12, 30));
    test_support::TempDir dir;
    model.save(dir.file("model.json"));
    auto loaded = bls::BroadLearningSystem::load(dir.file("model.json"));
    INFO("update " << bls::toString(update));
    CHECK(loaded.predict(data.X) == model.predict(data.X));
    CHECK(loaded.weights() == model.weights());
    // Learning continues identically: the learner state (A+ or P) was stored exactly.
    model.addSamples(data.X.bottomRows(38), data.Y.bottomRows(38));
    loaded.addSamples(data.X.bottomRows(38), data.Y.bottomRows(38));
    CHECK(loaded.predict(data.X) == model.predict(data.X));
    model.addEnhancementNodes(4);
    loaded.addEnhancementNodes(4);
    CHECK(loaded.predict(data.X) == model.predict(data.X));
  }
}

TEST_CASE("bad model files fail with the file and key named") {
  common::Random rng(44);
  const bls_test::Dataset data = bls_test::nonlinearMap(20, 0.05, rng);
  bls::BroadLearningSystem model(smallConfig(bls::UpdateMethod::recursive_ridge));
  model.fit(data.X, data.Y);
  const common::Json good = model.toJson();
  const auto expectError = [&](common::Json doc, const std::string& needle) {
    INFO("expected an error containing " << needle);
    try {
      bls::BroadLearningSystem::fromJson(doc, "m.json");
      FAIL("no error");
    } catch (const common::InputError& e) {
      const std::string what = e.what();
      CHECK(what.find("m.json") != std::string::npos);
      CHECK(what.find(needle) != std::string::npos);
    }
  };
  common::Json doc = good;
  doc["kind"] = "skill";
  expectError(doc, "kind");
  doc = good;
  doc["weights"].erase(0);
  expectError(doc, "weights");
  doc = good;
  doc["feature_windows"][1]["low"][2] = "x";
  expectError(doc, "feature_windows[1].low");
  doc = good;
  doc["config"]["ridge"] = 0.0;  // recursive_ridge needs ridge > 0
  expectError(doc, "ridge");
  doc = good;
  doc["config"]["updat"] = "greville";
  expectError(doc, "updat");
  doc = good;
  doc["inverse_gram"][0][0] = nullptr;
  expectError(doc, "inverse_gram[0][0]");
  doc = good;
  doc["normalizer"]["scale"][0] = -1.0;
  expectError(doc, "normalizer.scale");
  doc = good;
  doc["enhancement_groups"][0]["weights_t"][0].erase(0);
  expectError(doc, "enhancement_groups[0].weights_t[0]");
  test_support::TempDir dir;
  CHECK_THROWS_AS(bls::BroadLearningSystem::load(dir.write("broken.json", "{\"kind\": ")), common::InputError);
}

TEST_CASE("a model without its samples stays the same size, reloads exactly and refuses new nodes") {
  common::Random rng(45);
  const bls_test::Dataset data = bls_test::nonlinearMap(400, 0.05, rng);
  for (const auto update : {bls::UpdateMethod::greville, bls::UpdateMethod::recursive_ridge}) {
    bls::Config c = smallConfig(update);
    c.keep_samples = false;
    bls::BroadLearningSystem model(c);
    model.fit(data.X.topRows(12), data.Y.topRows(12));
    model.addSamples(data.X.middleRows(12, 20), data.Y.middleRows(12, 20));
    const std::size_t size_early = model.toJson().dump().size();
    for (Eigen::Index i = 32; i < 400; ++i) model.addSamples(data.X.row(i), data.Y.row(i));
    INFO("update " << bls::toString(update));
    CHECK(model.samples() == 400);
    CHECK(model.sampleInputs().rows() == 0);
    const common::Json doc = model.toJson();
    CHECK(!doc.contains("samples"));
    CHECK(doc["samples_seen"] == 400);
    // Only the digits of the numbers may change: the file does not grow with the samples.
    CHECK(doc.dump().size() < size_early + size_early / 4);
    auto loaded = bls::BroadLearningSystem::fromJson(doc, "m.json");
    CHECK(loaded.samples() == 400);
    CHECK(loaded.weights() == model.weights());
    model.addSamples(data.X.topRows(5), data.Y.topRows(5));
    loaded.addSamples(data.X.topRows(5), data.Y.topRows(5));
    CHECK(loaded.predict(data.X) == model.predict(data.X));
    CHECK_THROWS_AS(model.addEnhancementNodes(2), std::logic_error);
    common::Json with_samples = doc;
    with_samples["samples"] = {{"inputs", common::Json::array()}, {"targets", common::Json::array()}};
    CHECK_THROWS_AS(bls::BroadLearningSystem::fromJson(with_samples, "m.json"), common::InputError);
  }
}

TEST_CASE("a version 1 greville model file (every sample and A+) is still read") {
  common::Random rng(46);
  const bls_test::Dataset data = bls_test::nonlinearMap(60, 0.05, rng);
  bls::BroadLearningSystem model(smallConfig(bls::UpdateMethod::greville));
  model.fit(data.X.topRows(20), data.Y.topRows(20));
  model.addSamples(data.X.middleRows(20, 20), data.Y.middleRows(20, 20));
  // What the earlier format wrote: A+ (k x N) of the samples instead of P and G, no keep_samples, no count.
  common::Json v1 = model.toJson();
  v1["format_version"] = 1;
  v1["config"].erase("keep_samples");
  v1.erase("samples_seen");
  v1.erase("pinv_times_a");
  v1.erase("pinv_gram");
  const Eigen::MatrixXd A = model.features(data.X.topRows(40));
  const Eigen::MatrixXd pinv = bls::pseudoInverse(A, 1e-12);
  common::Json rows = common::Json::array();
  for (Eigen::Index i = 0; i < pinv.rows(); ++i) {
    common::Json row = common::Json::array();
    for (Eigen::Index j = 0; j < pinv.cols(); ++j) row.push_back(pinv(i, j));
    rows.push_back(std::move(row));
  }
  v1["pseudo_inverse"] = std::move(rows);
  auto loaded = bls::BroadLearningSystem::fromJson(v1, "old.json");
  CHECK(loaded.config().keep_samples);
  CHECK(loaded.samples() == 40);
  CHECK(loaded.predict(data.X) == model.predict(data.X));
  CHECK(bls_test::relativeError(loaded.pinvTimesA(), pinv * A) <= 1e-12);
  CHECK(bls_test::relativeError(loaded.pinvGram(), pinv * pinv.transpose()) <= 1e-12);
  loaded.addEnhancementNodes(2);  // the samples came along: the model can still grow
  CHECK(loaded.nodes() == model.nodes() + 2);
  common::Json future = model.toJson();
  future["format_version"] = 3;
  CHECK_THROWS_AS(bls::BroadLearningSystem::fromJson(future, "new.json"), common::InputError);
}
