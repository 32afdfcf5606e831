// policy.type "external": a model the embedding program supplies (the Python module's seam), under the harness's own
// step rules, relabelling and logs. A model that is the C++ BLS reproduces the bls policy's attempts bit for bit.
#include <catch2/catch.hpp>

#include <stdexcept>

#include "common/input_error.hpp"
#include "tasks/peg_ring/bls_policy.hpp"
#include "tasks/peg_ring/external_policy.hpp"
#include "tasks/peg_ring/run.hpp"
#include "support/paths.hpp"

using namespace tasks::peg_ring;

namespace {

PolicySpec asBls(PolicySpec spec) {
  spec.type = PolicyType::Bls;
  return spec;
}

struct Counts {
  int calibrations = 0, predictions = 0, updates = 0, samples = 0, ends = 0;
};

/// The bls policy's model behind the CorrectionModel interface, counting what it is asked.
class BlsModel final : public CorrectionModel {
 public:
  BlsModel(PolicySpec spec, std::uint64_t seed, Counts& counts, int throw_at_prediction)
      : policy_(asBls(std::move(spec)), seed), counts_(counts), throw_at_(throw_at_prediction) {}
  void calibrate(const std::vector<LabelledSample>& s) override {
    ++counts_.calibrations;
    policy_.calibrate(s);
  }
  Eigen::Vector2d predict(const Wrench& w) override {
    if (++counts_.predictions == throw_at_) throw std::runtime_error("model failed");
    return *policy_.predictCorrection(w);
  }
  void update(const std::vector<LabelledSample>& s) override {
    ++counts_.updates;
    counts_.samples += static_cast<int>(s.size());
    policy_.learn(s);
  }
  void endInsertion(bool, const std::vector<AttemptObservation>&) override { ++counts_.ends; }

 private:
  BlsPolicy policy_;
  Counts& counts_;
  int throw_at_;
};

std::vector<TrialRecord> runWith(const std::string& type, Counts* counts = nullptr, int throw_at = 0) {
  if (counts)
    setCorrectionModelFactory([counts, throw_at](const PolicySpec& spec, std::uint64_t seed) {
      return std::make_unique<BlsModel>(spec, seed, *counts, throw_at);
    });
  const PegRingSpec spec = loadPegRingSpec(test_support::sourceDir() + "/experiments/peg_ring.json",
                                           {"trials.insertions=4", "table.checkpoints=[0]", "table.window=4",
                                            "trials.max_attempts=6", "policy.type=" + type});
  std::vector<TrialRecord> trials;
  RunCallbacks callbacks;
  callbacks.on_trial = [&](const TrialRecord& t) { trials.push_back(t); };
  try {
    runPegRing(spec, type, 1, callbacks);
  } catch (...) {
    setCorrectionModelFactory({});
    throw;
  }
  setCorrectionModelFactory({});
  return trials;
}

}  // namespace

TEST_CASE("external policy: the C++ BLS as an external model gives the bls policy's attempts", "[peg_ring][external]") {
  const auto bls = runWith("bls");
  Counts counts;
  const auto external = runWith("external", &counts);
  REQUIRE(external.size() == bls.size());
  int failed_attempts = 0, successes_after_search = 0;
  for (std::size_t i = 0; i < bls.size(); ++i) {
    INFO("insertion " << i);
    REQUIRE(external[i].attempts == bls[i].attempts);
    REQUIRE(external[i].attempt_log.size() == bls[i].attempt_log.size());
    for (std::size_t k = 0; k < bls[i].attempt_log.size(); ++k) {
      CHECK(external[i].attempt_log[k].point_m == bls[i].attempt_log[k].point_m);
      CHECK(external[i].attempt_log[k].wrench == bls[i].attempt_log[k].wrench);
      CHECK_FALSE(external[i].attempt_log[k].has_prediction);  // asked for decisions only
    }
    CHECK(external[i].model_samples == bls[i].model_samples);
    failed_attempts += bls[i].success ? bls[i].attempts - 1 : bls[i].attempts;
    successes_after_search += bls[i].success && bls[i].attempts > 1 ? 1 : 0;
  }
  CHECK(failed_attempts > 0);
  // Calibrated once; asked once per failed attempt (the budget's last too); told of every insertion's end; taught
  // after every success that followed a search, with the relabelled failed attempts.
  CHECK(counts.calibrations == 1);
  CHECK(counts.predictions == failed_attempts);
  CHECK(counts.ends == static_cast<int>(bls.size()));
  CHECK(counts.updates == successes_after_search);
  CHECK(counts.samples == external.back().model_samples - 8);
}

TEST_CASE("external policy: refused without a factory, and a model exception ends the run", "[peg_ring][external]") {
  try {
    runWith("external");
    FAIL("no factory, yet the experiment parsed");
  } catch (const common::InputError& e) {
    CHECK(e.where().key_path == "policy.type");
    CHECK(std::string(e.what()).find("'external'") != std::string::npos);
  }
  Counts counts;
  CHECK_THROWS_WITH(runWith("external", &counts, 2), "model failed");
}
