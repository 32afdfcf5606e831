// Why the raw-input BLS needed more probes on the arm's soft landing (issue 28 follow-up, development seeds
// only). The soft landing makes the calibration wrenches one pattern turned with the probe's direction (every
// seed's eight probes read alike), and the first attempts, 1-5 mm off where the peg rests flat on the ring's
// top, read a weaker lateral force and a larger f_z/|F| than the 2 mm probes at the hole's edge: the input
// leaves the probes' circle, and with eight samples two policy-weight draws (seeds 1005, 1010) extrapolate
// the correction's direction to the wrong side. Sixteen probes (experiments/peg_ring_arm.json) pin it.
// Insertion 0..9's first attempt is predicted before or after few updates, so this is the calibration's work.
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "support/paths.hpp"
#include "tasks/peg_ring/run.hpp"
#include "tasks/peg_ring/spec.hpp"

using namespace tasks::peg_ring;

namespace {

constexpr int kArmCalInsertions = 10;

/// Angle (deg) between the first attempt's predicted correction and the true one, per insertion.
std::vector<double> armCalFirstAngles(std::uint64_t seed, const std::vector<std::string>& sets) {
  std::vector<std::string> overrides = {"trials.insertions=" + std::to_string(kArmCalInsertions),
                                        "table.checkpoints=[0]", "table.window=1"};
  overrides.insert(overrides.end(), sets.begin(), sets.end());
  const PegRingSpec spec = loadPegRingSpec(test_support::sourceDir() + "/experiments/peg_ring_arm.json", overrides);
  std::vector<double> angles_deg;
  RunCallbacks callbacks;
  callbacks.on_trial = [&](const TrialRecord& t) {
    if (t.attempt_log.empty() || !t.attempt_log.front().has_prediction) return;
    const AttemptRecord& a = t.attempt_log.front();
    const Eigen::Vector2d truth = a.ring_center_m - a.point_m, p = a.prediction_m;
    const double cross = truth.x() * p.y() - truth.y() * p.x();
    angles_deg.push_back(std::abs(std::atan2(cross, truth.dot(p))) * 180.0 / M_PI);
  };
  runPegRing(spec, "bls", seed, callbacks);
  return angles_deg;
}

int armCalMisses(const std::vector<double>& angles_deg) {
  int misses = 0;
  for (const double a : angles_deg) misses += a > 45.0 ? 1 : 0;
  return misses;
}

}  // namespace

TEST_CASE("peg-ring arm: sixteen soft-landing probes point the raw BLS's first corrections at the hole",
          "[peg_ring][arm][calibration]") {
  int misses_16 = 0, misses_8 = 0;
  for (const std::uint64_t seed : {1005u, 1010u}) {
    const std::vector<double> with16 = armCalFirstAngles(seed, {});
    const std::vector<double> with8 = armCalFirstAngles(seed, {"policy.calibration_directions=8"});
    REQUIRE(with16.size() == static_cast<std::size_t>(kArmCalInsertions));
    REQUIRE(with8.size() == static_cast<std::size_t>(kArmCalInsertions));
    misses_16 += armCalMisses(with16);
    misses_8 += armCalMisses(with8);
  }
  INFO("first attempts more than 45 deg off the true correction: 16 probes " << misses_16 << ", 8 probes "
                                                                            << misses_8 << " (of 20)");
  // Measured: 2 with sixteen probes, 7 with eight (the full 32-point crescent: 0 and 6). Sixteen probes keep
  // at least 9 of 10 first corrections within 45 deg and cut the misses at least threefold.
  CHECK(misses_16 <= 2);
  CHECK(misses_8 >= 3 * std::max(misses_16, 1));
}
