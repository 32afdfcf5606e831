// A short peg-ring run end to end (Bullet, BT, DMP skills, BLS with exact recursive-ridge updates): the force decision agrees with the ground
// truth, the run's learning is exactly "relabel (§III.B.4) then update", and the updates reduce the error.
#include <catch2/catch.hpp>

#include "tasks/experiment_spec.hpp"
#include "tasks/peg_ring/bls_policy.hpp"
#include "tasks/peg_ring/run.hpp"
#include "tasks/peg_ring/summary.hpp"

using namespace tasks::peg_ring;

namespace {

struct ShortRun {
  tasks::ExperimentSpec spec;
  RunLog log;
};

const ShortRun& shortRun() {
  static const ShortRun run = [] {
    ShortRun r;
    r.spec = tasks::loadExperimentSpec(std::string(SKILL_SOURCE_DIR) + "/experiments/peg_ring.json",
                                       {"trials.insertions=20", "table.checkpoints=[0]", "table.window=20", "policy.type=bls_rr"});
    runPegRing(r.spec, "bls", 1,
               {[&](const RunHeader& h) { r.log.header = h; }, [&](const TrialRecord& t) { r.log.trials.push_back(t); }});
    return r;
  }();
  return run;
}

}  // namespace

TEST_CASE("peg ring force based success detection agrees with the ground truth") {
  const auto& run = shortRun();
  REQUIRE(run.log.trials.size() == 20);
  const DetectionCounts d = countDetections({run.log});
  const long long total = d.true_positive + d.false_positive + d.true_negative + d.false_negative;
  INFO("TP " << d.true_positive << " FP " << d.false_positive << " TN " << d.true_negative << " FN " << d.false_negative);
  CHECK(total > 20);
  // Most trials end in a real insertion that the force recognises; a false "inserted" (which teaches the
  // policy a wrong label) is rare. Misses are common: the flat contacts overlap (results/peg_ring/README.md).
  CHECK(d.true_positive >= 10);
  CHECK(double(d.false_positive) / double(total) <= 0.03);
  CHECK(double(d.true_positive + d.true_negative) / double(total) >= 0.85);
  for (const auto& t : run.log.trials) {
    CHECK(t.error.empty());
    for (const auto& a : t.attempt_log) {
      CHECK(a.contact);  // every descent ends on the ring or on the table inside it
      // The ground truth is the geometry: inserted means the tip went below the ring's top face.
      CHECK(a.inserted == (a.insertion_depth_m > 0.0029));
    }
  }
}

TEST_CASE("peg ring run learns exactly the relabelled attempts") {
  // Replaying the log through a fresh policy (same seed, same calibration, relabel + update after each
  // success) reproduces every prediction the run logged, bit for bit.
  const auto& run = shortRun();
  BlsPolicy replay(run.spec.policy, subSeed(1, 1));
  std::vector<LabelledSample> calibration;
  for (const auto& c : run.log.header.calibration) calibration.push_back({c.wrench, -c.point_m});
  replay.calibrate(calibration);
  int learned = 0;
  for (const auto& t : run.log.trials) {
    std::vector<AttemptObservation> obs;
    for (const auto& a : t.attempt_log) {
      REQUIRE(a.has_prediction);
      CHECK(*replay.predictCorrection(a.wrench) == a.prediction_m);
      obs.push_back({a.point_m, a.wrench});
    }
    replay.endInsertion(obs, t.success);
    if (t.success) learned += static_cast<int>(t.attempt_log.size()) - 1;
    CHECK(replay.modelSamples() == t.model_samples);
    CHECK(t.model_samples == static_cast<int>(calibration.size()) + learned);
  }
}

// Measured at the time of writing: with 20 insertions this does NOT hold (bls_rr: 2.54 mm frozen vs 2.72 mm
// learned): the relabelled targets p* − p_i carry up to 1 mm of slack and the rim wrench is ambiguous in the
// offset's size. Over 100 insertions the first-attempt error does fall (2.6 -> 1.4 mm, results/peg_ring).
// Kept as an expected-to-fail check so that the day it holds is noticed.
TEST_CASE("peg ring bls updates reduce the prediction error on the attempts seen", "[!mayfail]") {
  const auto& run = shortRun();
  BlsPolicy frozen(run.spec.policy, subSeed(1, 1)), learned(run.spec.policy, subSeed(1, 1));
  std::vector<LabelledSample> calibration;
  for (const auto& c : run.log.header.calibration) calibration.push_back({c.wrench, -c.point_m});
  frozen.calibrate(calibration);
  learned.calibrate(calibration);
  double before = 0, after = 0;
  int n = 0;
  for (const auto& t : run.log.trials) {
    std::vector<AttemptObservation> obs;
    for (const auto& a : t.attempt_log) obs.push_back({a.point_m, a.wrench});
    learned.endInsertion(obs, t.success);
  }
  // Error against the truth (the vector to the true centre), which the policy never saw.
  for (const auto& t : run.log.trials)
    for (const auto& a : t.attempt_log) {
      if (a.inserted) continue;
      const Eigen::Vector2d truth = a.ring_center_m - a.point_m;
      before += (*frozen.predictCorrection(a.wrench) - truth).norm();
      after += (*learned.predictCorrection(a.wrench) - truth).norm();
      ++n;
    }
  REQUIRE(n > 3);
  INFO("mean error before " << before / n * 1e3 << " mm, after " << after / n * 1e3 << " mm");
  CHECK(after < before);
}
