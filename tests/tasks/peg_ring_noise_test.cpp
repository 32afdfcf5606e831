// The peg-ring task under heavy, unfiltered F/T noise (σ = 1 N per force axis, 0.03 N·m per torque axis, the
// sensor's own low-pass off): the guard, the success test and the timeout read windowed signals, so the run
// must neither stop in free air nor miss insertions. Before they did (a guard on one raw sample, the timeout
// decided on one raw sample, a restarted descent on its old clock), the same run needed ≈ 17 attempts per
// insertion, succeeded in 25 % of them and missed 113 insertions. The policy is the calibrated BLS without
// learning (`bls_frozen`), so that the test is about the sensing: with learning on at this noise, `bls` lost
// 1 of the 60 insertions (measured: a 6 mm predicted jump from a noisy wrench, then 20 attempts at 1.0-1.3 mm
// from the centre), a property of learning from noisy wrenches, not of the decisions. The one false success
// this run had (seed 3, insertion 6: the peg resting flat on the ring's top 5 mm off centre, |f - f_d| =
// 1.97 N < h2 = 2 N; 1.77 N even at the realistic sensor) is what the success test's depth check
// (sensing.success_depth_m) removes: with it set to 0 the last check fails.
#include <catch2/catch.hpp>

#include "tasks/peg_ring/spec.hpp"
#include "tasks/peg_ring/run.hpp"
#include "tasks/peg_ring/summary.hpp"
#include "support/paths.hpp"

using namespace tasks::peg_ring;

TEST_CASE("peg ring sensing survives unfiltered noise of 1 N and 0.03 N m") {
  constexpr int kInsertions = 20;
  const auto spec = tasks::peg_ring::loadPegRingSpec(
      test_support::sourceDir() + "/experiments/peg_ring.json",
      {"trials.insertions=" + std::to_string(kInsertions), "table.checkpoints=[0]",
       "table.window=" + std::to_string(kInsertions), "world.sensor.force_noise_std_n=1.0",
       "world.sensor.torque_noise_std_nm=0.03", "world.sensor.lowpass_cutoff_hz=0", "policy.type=bls_frozen"});
  std::vector<RunLog> logs;
  int trials = 0, successes = 0, errors = 0;
  for (std::uint64_t seed : {1, 2, 3}) {
    RunLog log;
    runPegRing(spec, "noisy", seed,
               {[&](const RunHeader& h) { log.header = h; }, [&](const TrialRecord& t) { log.trials.push_back(t); }});
    for (const auto& t : log.trials) {
      ++trials;
      successes += t.success ? 1 : 0;
      errors += t.error.empty() ? 0 : 1;
    }
    logs.push_back(std::move(log));
  }
  const DetectionCounts d = countDetections(logs);
  INFO("success " << successes << "/" << trials << ", TP " << d.true_positive << " FP " << d.false_positive
                  << " TN " << d.true_negative << " FN " << d.false_negative);
  REQUIRE(trials == 3 * kInsertions);
  CHECK(errors == 0);
  CHECK(double(successes) / trials >= 0.99);
  // Missed insertions: the peg was in the hole and the force said it was not.
  CHECK(double(d.false_negative) <= 0.02 * double(d.true_positive + d.false_negative));
  CHECK(d.false_positive == 0);
}
