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
  // The A that learning used (rows added in chunks of 40, 1, 19, columns added later) is bit-identical to
  // the A computed afresh from the stored layers, here and after a save/load.
  CHECK(model.trainingMatrix() == model.features(data.X));
  CHECK(model.sampleInputs() == data.X);
  test_support::TempDir dir;
  model.save(dir.file("m.json"));
  const auto loaded = bls::BroadLearningSystem::load(dir.file("m.json"));
  CHECK(loaded.trainingMatrix() == model.trainingMatrix());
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
