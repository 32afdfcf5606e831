// The BLS policy on a synthetic contact model (no physics): calibration, relabelled learning, frozen.
#include "tasks/peg_ring/bls_policy.hpp"

#include <catch2/catch.hpp>

#include "common/random.hpp"

using namespace tasks::peg_ring;

namespace {

// A smooth stand-in for the contact wrench at offset e (m) of the peg from the hole: the torque turns
// with the direction of e and both halves saturate with |e|, as a peg resting on the ring's rim does.
Wrench syntheticWrench(const Eigen::Vector2d& e) {
  const double r = e.norm();
  const Eigen::Vector2d dir = r > 0 ? Eigen::Vector2d(e / r) : Eigen::Vector2d::UnitX();
  const double mag = std::tanh(r / 0.002);
  Wrench w;
  w << -3 * mag * dir.x(), -3 * mag * dir.y(), -8 - 2 * mag, 0.15 * mag * dir.y(), -0.15 * mag * dir.x(), 0.0;
  return w;
}

std::vector<LabelledSample> calibration(int k, double radius) {
  std::vector<LabelledSample> s;
  for (int i = 0; i < k; ++i) {
    const double a = 2 * M_PI * i / k;
    const Eigen::Vector2d e = radius * Eigen::Vector2d(std::cos(a), std::sin(a));
    s.push_back({syntheticWrench(e), -e});
  }
  return s;
}

double heldOutError(const Policy& p, std::uint64_t seed) {
  common::Random rng(seed);
  double sum = 0;
  for (int i = 0; i < 200; ++i) {
    const double r = 0.001 + 0.004 * rng.uniform(0, 1), a = 2 * M_PI * rng.uniform(0, 1);
    const Eigen::Vector2d e = r * Eigen::Vector2d(std::cos(a), std::sin(a));
    sum += (*p.predictCorrection(syntheticWrench(e)) + e).norm();
  }
  return sum / 200;
}

// Insertions against the synthetic model: success when within 1 mm of the hole at the origin.
void learn(Policy& p, int insertions, std::uint64_t seed) {
  common::Random rng(seed);
  for (int n = 0; n < insertions; ++n) {
    const double r = 0.001 + 0.004 * rng.uniform(0, 1), a = 2 * M_PI * rng.uniform(0, 1);
    Eigen::Vector2d point = r * Eigen::Vector2d(std::cos(a), std::sin(a));
    p.beginInsertion(point);
    std::vector<AttemptObservation> attempts;
    bool ok = false;
    for (int k = 1; k <= 30 && !ok; ++k) {
      attempts.push_back({point, syntheticWrench(point)});
      ok = point.norm() < 0.001;
      if (!ok) point = p.nextPoint(attempts.back(), k);
    }
    p.endInsertion(attempts, ok);
  }
}

}  // namespace

TEST_CASE("bls policies learn from relabelled attempts and the frozen one does not") {
  tasks::PolicySpec spec;
  spec.bls.feature_windows = 4;
  spec.bls.nodes_per_window = 6;
  spec.bls.enhancement_nodes = 40;
  for (auto type : {tasks::PolicyType::Bls, tasks::PolicyType::BlsRecursiveRidge, tasks::PolicyType::BlsFrozen}) {
    INFO(tasks::policyTypeName(type));
    spec.type = type;
    auto policy = makePolicy(spec, 5);
    policy->calibrate(calibration(8, 0.002));
    CHECK(policy->modelSamples() == 8);
    const double before = heldOutError(*policy, 99);
    learn(*policy, 60, 17);
    const double after = heldOutError(*policy, 99);
    if (type == tasks::PolicyType::BlsFrozen) {
      CHECK(policy->modelSamples() == 8);
      CHECK(after == before);
    } else if (type == tasks::PolicyType::Bls) {
      // Greville's update is exact minimum-norm interpolation (no ridge): on nearly collinear wrenches with
      // label noise it may get worse, not better (see results/peg_ring/README.md). It must stay finite.
      CHECK(policy->modelSamples() > 8);
      CHECK(std::isfinite(after));
    } else {
      CHECK(policy->modelSamples() > 8);
      // Labels carry the slack of the hole (p* is anywhere within the 1 mm clearance), so the gain is modest.
      CHECK(after < 0.95 * before);
    }
  }
}

TEST_CASE("the bls policy's step follows its prediction and is clipped") {
  tasks::PolicySpec spec;
  spec.type = tasks::PolicyType::Bls;
  spec.max_correction_m = 0.001;
  BlsPolicy p(spec, 1);
  p.calibrate(calibration(8, 0.002));
  const Eigen::Vector2d at(0.01, 0.02);
  p.beginInsertion(at);
  const Wrench w = syntheticWrench({0.003, 0});
  const Eigen::Vector2d next = p.nextPoint({at, w}, 1);
  CHECK((next - at).norm() <= 0.001 + 1e-15);
  CHECK((next - at).normalized().dot(p.predictCorrection(w)->normalized()) > 1 - 1e-12);
}
