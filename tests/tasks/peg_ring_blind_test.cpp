// The peg-ring policies decide from the robot's own sensing: with the truth they could be handed (the ring's
// pose) replaced by garbage, every run of a non-oracle policy writes the very same log, while the oracle,
// the one policy given the truth, is fooled. The logs' truth columns are the evaluation's, never corrupted.
#include <catch2/catch.hpp>

#include "tasks/peg_ring/record_json.hpp"
#include "tasks/peg_ring/run.hpp"
#include "tasks/peg_ring/spec.hpp"
#include "support/paths.hpp"

using namespace tasks::peg_ring;

namespace {

constexpr int kBlindInsertions = 3;

/// The ring "stands" 25 mm away and tilted: an oracle that reads it goes nowhere near the hole.
void garbage(sim::GroundTruth& truth) {
  for (std::size_t i = 0; i < truth.body_names.size(); ++i)
    if (truth.body_names[i] == "ring")
      truth.body_poses[i] = Eigen::Translation3d(0.025, -0.02, 0.01) * Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()) *
                            truth.body_poses[i];
}

struct Run {
  std::string log;                             ///< the run's log as bytes (header, then one line per trial)
  std::vector<Eigen::Vector2d> start_centres;  ///< the ring's true centre when each trial began
  int attempts = 0;                            ///< over all trials
};

Run run(const std::string& policy, bool corrupt, const std::string& extra = "policy.relabel=paper") {
  const PegRingSpec spec = loadPegRingSpec(
      test_support::sourceDir() + "/experiments/peg_ring.json",
      {"trials.insertions=" + std::to_string(kBlindInsertions), "table.checkpoints=[0]",
       "table.window=" + std::to_string(kBlindInsertions), "policy.type=" + policy, "trials.max_attempts=6", extra});
  Run out;
  RunCallbacks callbacks{[&](const RunHeader& h) { out.log += toJson(h).dump() + "\n"; },
                         [&](const TrialRecord& t) {
                           out.log += toJson(t).dump() + "\n";
                           out.start_centres.push_back(t.ring_center_m);
                           out.attempts += t.attempts;
                         }};
  if (corrupt) callbacks.corrupt_policy_truth = garbage;
  runPegRing(spec, policy, 1, callbacks);
  return out;
}

}  // namespace

TEST_CASE("peg-ring: garbage truth changes no log of a policy that does not read it", "[peg_ring][blind]") {
  for (const char* policy : {"bls", "bls_rr", "spiral", "random", "torque_direction"}) {
    INFO(policy);
    const std::string honest = run(policy, false).log;
    CHECK(honest.size() > 1000);
    CHECK(run(policy, true).log == honest);
  }
  // The located-centre labels: after each success the LocateCentre leaf feels for the hole's wall.
  const std::string located = run("bls_rr", false, "policy.relabel=located_centre").log;
  CHECK(located != run("bls_rr", false).log);
  CHECK(run("bls_rr", true, "policy.relabel=located_centre").log == located);
}

TEST_CASE("peg-ring: the oracle is fooled by garbage truth (the corruption reaches the policy's truth)",
          "[peg_ring][blind]") {
  const Run honest = run("oracle", false);
  const Run fooled = run("oracle", true);
  INFO("attempts: honest " << honest.attempts << ", fooled " << fooled.attempts);
  CHECK(fooled.attempts > honest.attempts);
  // The evaluation reads the real truth: each trial's fresh world logs the same true centre in both runs (the
  // free ring then moves where the fooled oracle pushes it, so later centres may differ).
  CHECK(fooled.start_centres == honest.start_centres);
  CHECK(honest.start_centres.size() == static_cast<std::size_t>(kBlindInsertions));
}
