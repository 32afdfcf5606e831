// A short peg-ring run end to end (Bullet, BT, DMP skills, the default experiment: realistic sensor and robot),
// once with the paper's Greville update (`bls`) and once with the exact recursive ridge (`bls_rr`): the force
// decision agrees with the ground truth, the run's learning is exactly "relabel (§III.B.4) then update", and
// the updates make the model better at attempts it has not learned from.
#include <catch2/catch.hpp>

#include "common/random.hpp"
#include "tasks/peg_ring/spec.hpp"
#include "tasks/peg_ring/bls_policy.hpp"
#include "tasks/peg_ring/run.hpp"
#include "tasks/peg_ring/summary.hpp"
#include "support/paths.hpp"

using namespace tasks::peg_ring;

namespace {

constexpr int kInsertions = 30;
constexpr int kHeldOutInsertions = 80;  // the held-out check's frozen run
constexpr int kLearnedFrom = 50;        // it learns insertions [0, 50) and tests on [50, 80)

struct ShortRun {
  tasks::peg_ring::PegRingSpec spec;
  RunLog log;
};

ShortRun makeRun(const std::string& policy, int insertions = kInsertions) {
  ShortRun r;
  r.spec = tasks::peg_ring::loadPegRingSpec(test_support::sourceDir() + "/experiments/peg_ring.json",
                                     {"trials.insertions=" + std::to_string(insertions), "table.checkpoints=[0]",
                                      "table.window=" + std::to_string(insertions), "policy.type=" + policy});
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

const ShortRun& frozenRun() {
  static const ShortRun run = makeRun("bls_frozen", kHeldOutInsertions);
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

TEST_CASE("the depth success rule ignores the wrench and agrees with the ground truth on every attempt") {
  // h2 = 1 mN: under the force rule almost nothing would count as inserted. The depth rule does not read it.
  tasks::peg_ring::PegRingSpec spec = tasks::peg_ring::loadPegRingSpec(
      test_support::sourceDir() + "/experiments/peg_ring.json",
      {"trials.insertions=12", "table.checkpoints=[0]", "table.window=12", "policy.type=bls_frozen",
       "sensing.success_rule=depth", "sensing.success_threshold_n=0.001"});
  RunLog log;
  runPegRing(spec, "bls_frozen", 1,
             {[&](const RunHeader& h) { log.header = h; }, [&](const TrialRecord& t) { log.trials.push_back(t); }});
  REQUIRE(log.trials.size() == 12u);
  const DetectionCounts d = countDetections({log});
  INFO("TP " << d.true_positive << " FP " << d.false_positive << " TN " << d.true_negative << " FN " << d.false_negative);
  CHECK(d.false_positive == 0);
  CHECK(d.false_negative == 0);
  CHECK(d.true_positive == 12);
  for (const auto& t : log.trials) CHECK(t.success);
}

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

static void checkLearnsExactlyTheRelabelledAttempts(const ShortRun& run) {
  // Replaying the log through a fresh policy (same seed, same calibration, relabel + update after each
  // success) reproduces every prediction the run logged, bit for bit.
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

TEST_CASE("peg ring run learns exactly the relabelled attempts") {
  SECTION("bls_rr") { checkLearnsExactlyTheRelabelledAttempts(shortRun()); }
  SECTION("bls (Greville)") {
    for (const auto& t : grevilleRun().log.trials) CHECK(t.success);
    checkLearnsExactlyTheRelabelledAttempts(grevilleRun());
  }
}

// Frozen (calibration only) against learned from the first 50 insertions of a bls_frozen run (so that
// both updates learn from and are scored on the same attempts), scored on the failed attempts of the last
// 30, which neither has learned from, against the true vector to the hole (which the policy never sees;
// its labels p* - p_i are off by up to the clearance: 0.49 mm on average).
// Measured on bls_frozen logs of seeds 1-10 (80 insertions each, ~55 held-out attempts a seed): learning
// moves the error 1.32 -> 1.21 mm (bls, better on 10 of 10 seeds, ratio 0.87-0.98) and -> 1.13 mm (bls_rr,
// 10 of 10, 0.79-0.93). On the learning policy's own run the Greville gain is gone: bls runs of seeds 1-6,
// replayed the same way, give 1.27 -> 1.32 mm (better on 2 of 6).
// Learning from 20 insertions (~40 samples) does not show it either: 1.30 -> 1.28 (bls) and 1.21 mm
// (bls_rr) on insertions 50-59, worse on several seeds (seed 1 of a 30-insertion run: 0.86 -> 1.37 and
// 1.44 mm). Not the label noise: the true vectors as labels give the same (1.20 and 1.12 mm at 50). The
// wrench carries more (a cubic polynomial fitted on other seeds' ~1000 attempts: 0.42 mm), but ~40
// samples teach no regressor more than the 8 calibration probes do (cubic 2.6 mm, linear 1.29 mm); ~100
// teach a cubic 0.80 mm.
static void checkHeldOutGain(tasks::peg_ring::PolicyType update) {
  const auto& run = frozenRun();
  auto spec = run.spec.policy;
  spec.type = update;
  BlsPolicy frozen(spec, common::mixSeed(1, 1)), learned(spec, common::mixSeed(1, 1));
  frozen.calibrate(calibrationSamples(run.log.header));
  learned.calibrate(calibrationSamples(run.log.header));
  for (int i = 0; i < kLearnedFrom; ++i) learned.endInsertion(observations(run.log.trials[i]), run.log.trials[i].success);
  double before = 0, after = 0;
  int n = 0;
  for (int i = kLearnedFrom; i < kHeldOutInsertions; ++i)
    for (const auto& a : run.log.trials[i].attempt_log) {
      if (a.inserted) continue;
      const Eigen::Vector2d truth = a.ring_center_m - a.point_m;
      before += (*frozen.predictCorrection(a.wrench) - truth).norm();
      after += (*learned.predictCorrection(a.wrench) - truth).norm();
      ++n;
    }
  REQUIRE(n >= 30);
  INFO(tasks::peg_ring::policyTypeName(update) << ": " << n << " held-out attempts; mean error frozen " << before / n * 1e3 << " mm, learned "
              << after / n * 1e3 << " mm");
  CHECK(after < before);
}

TEST_CASE("peg ring bls_rr updates reduce the prediction error on attempts not learned from") {
  checkHeldOutGain(tasks::peg_ring::PolicyType::BlsRecursiveRidge);
}

TEST_CASE("peg ring greville updates reduce the prediction error on attempts not learned from") {
  checkHeldOutGain(tasks::peg_ring::PolicyType::Bls);
}
