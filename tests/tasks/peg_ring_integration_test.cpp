// A short peg-ring run end to end (Bullet, BT, DMP skills, the default experiment: realistic sensor and robot),
// once with the paper's Greville update (`bls`) and once with the exact recursive ridge (`bls_rr`): the force
// decision agrees with the ground truth, the run's learning is exactly "relabel (§III.B.4) then update", and
// the updates make the model better at attempts it has not learned from.
#include <catch2/catch.hpp>

#include "common/random.hpp"
#include "tasks/experiment_spec.hpp"
#include "tasks/peg_ring/bls_policy.hpp"
#include "tasks/peg_ring/run.hpp"
#include "tasks/peg_ring/summary.hpp"

using namespace tasks::peg_ring;

namespace {

constexpr int kInsertions = 30;
constexpr int kLearnedFrom = 20;  // the held-out check learns insertions [0, 20) and tests on [20, 30)

struct ShortRun {
  tasks::ExperimentSpec spec;
  RunLog log;
};

ShortRun makeRun(const std::string& policy) {
  ShortRun r;
  r.spec = tasks::loadExperimentSpec(std::string(SKILL_SOURCE_DIR) + "/experiments/peg_ring.json",
                                     {"trials.insertions=" + std::to_string(kInsertions), "table.checkpoints=[0]",
                                      "table.window=" + std::to_string(kInsertions), "policy.type=" + policy});
  runPegRing(r.spec, policy, 1,
             {[&](const RunHeader& h) { r.log.header = h; }, [&](const TrialRecord& t) { r.log.trials.push_back(t); }});
  return r;
}

const ShortRun& shortRun() {
  static const ShortRun run = makeRun("bls_rr");
  return run;
}

const ShortRun& grevilleRun() {
  static const ShortRun run = makeRun("bls");
  return run;
}

std::vector<LabelledSample> calibrationSamples(const RunHeader& header) {
  std::vector<LabelledSample> samples;
  for (const auto& c : header.calibration) samples.push_back({c.wrench, -c.point_m});
  return samples;
}

std::vector<AttemptObservation> observations(const TrialRecord& t) {
  std::vector<AttemptObservation> obs;
  for (const auto& a : t.attempt_log) obs.push_back({a.point_m, a.wrench});
  return obs;
}

}  // namespace

TEST_CASE("peg ring force based success detection agrees with the ground truth") {
  const auto& run = shortRun();
  REQUIRE(run.log.trials.size() == static_cast<std::size_t>(kInsertions));
  const DetectionCounts d = countDetections({run.log});
  const long long total = d.true_positive + d.false_positive + d.true_negative + d.false_negative;
  INFO("TP " << d.true_positive << " FP " << d.false_positive << " TN " << d.true_negative << " FN " << d.false_negative);
  CHECK(total > kInsertions);
  // A false "inserted" would teach the policy a wrong label: none. A miss (the peg in the hole but pressed
  // against its wall, beyond the clearance) costs one more attempt: rare.
  CHECK(d.false_positive == 0);
  CHECK(d.true_positive >= kInsertions - 1);
  CHECK(double(d.true_positive + d.true_negative) / double(total) >= 0.98);
  for (const auto& t : run.log.trials) {
    CHECK(t.error.empty());
    CHECK(t.success);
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
  BlsPolicy replay(run.spec.policy, common::mixSeed(1, 1));
  const auto calibration = calibrationSamples(run.log.header);
  replay.calibrate(calibration);
  int learned = 0;
  for (const auto& t : run.log.trials) {
    for (const auto& a : t.attempt_log) {
      REQUIRE(a.has_prediction);
      CHECK(*replay.predictCorrection(a.wrench) == a.prediction_m);
    }
    replay.endInsertion(observations(t), t.success);
    if (t.success) learned += static_cast<int>(t.attempt_log.size()) - 1;
    CHECK(replay.modelSamples() == t.model_samples);
    CHECK(t.model_samples == static_cast<int>(calibration.size()) + learned);
  }
}

// Frozen (calibration only) against learned from the first 20 insertions, both scored on the failed
// attempts of the last 10, which neither has learned from, against the true vector to the hole (which
// the policy never sees; its labels p* - p_i are off by up to the clearance).
static void checkHeldOutGain(const ShortRun& run, double max_ratio) {
  BlsPolicy frozen(run.spec.policy, common::mixSeed(1, 1)), learned(run.spec.policy, common::mixSeed(1, 1));
  frozen.calibrate(calibrationSamples(run.log.header));
  learned.calibrate(calibrationSamples(run.log.header));
  for (int i = 0; i < kLearnedFrom; ++i) learned.endInsertion(observations(run.log.trials[i]), run.log.trials[i].success);
  double before = 0, after = 0;
  int n = 0;
  for (int i = kLearnedFrom; i < kInsertions; ++i)
    for (const auto& a : run.log.trials[i].attempt_log) {
      if (a.inserted) continue;
      const Eigen::Vector2d truth = a.ring_center_m - a.point_m;
      before += (*frozen.predictCorrection(a.wrench) - truth).norm();
      after += (*learned.predictCorrection(a.wrench) - truth).norm();
      ++n;
    }
  REQUIRE(n >= 10);
  INFO(n << " held-out attempts; mean error frozen " << before / n * 1e3 << " mm, learned " << after / n * 1e3 << " mm");
  CHECK(after < max_ratio * before);
}

TEST_CASE("peg ring bls_rr updates reduce the prediction error on attempts not learned from") {
  checkHeldOutGain(shortRun(), 0.9);  // measured 1.41 -> 1.22 mm
}

TEST_CASE("peg ring greville updates reduce the prediction error on attempts not learned from") {
  const auto& run = grevilleRun();
  for (const auto& t : run.log.trials) CHECK(t.success);
  // Greville interpolates each new direction exactly (no ridge), label noise included: a smaller gain.
  checkHeldOutGain(run, 1.0);  // measured 1.34 -> 1.27 mm
}
