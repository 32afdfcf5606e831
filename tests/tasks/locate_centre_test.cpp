// Locating the hole's centre after a success (policy.relabel located_centre): in the Bullet world, with the
// datasheet sensor's noise and drifting bias, the peg is inserted off centre inside the 1 mm radial clearance
// of the 38 mm peg in the 40 mm hole, and the four guarded moves against the hole's wall must find the centre.
// The wall is the simulated ring (the moves stop because the solver's contact stops the peg, felt through the
// simulated F/T sensor). Locating reads only the robot's kinematics and its sensor: the context is never
// handed the truth (a run's blind test, tests/tasks/peg_ring_blind_test.cpp, covers the located labels).
#include <catch2/catch.hpp>

#include "sim/world.hpp"
#include "tasks/peg_ring/spec.hpp"
#include "tasks/peg_ring/context.hpp"
#include "tasks/peg_ring/policy.hpp"
#include "tasks/peg_ring/ring_truth.hpp"
#include "support/paths.hpp"

using namespace tasks::peg_ring;

namespace {

struct Located {
  PegRingContext::LocateState state = PegRingContext::LocateState::Off;
  Eigen::Vector2d centre_m = Eigen::Vector2d::Zero();
  Eigen::Vector2d true_centre_m = Eigen::Vector2d::Zero();
  bool inserted_before = false;
  double time_s = 0;
  double ring_moved_m = 0;  ///< how far locating pushed the (free) ring
};

/// One guarded descent at `offset_m` from the ring's centre, then locating.
Located insertAndLocate(const tasks::peg_ring::PegRingSpec& spec, const Eigen::Vector2d& offset_m) {
  const sim::WorldSpec& world_spec = spec.world;
  auto policy = makePolicy(spec.policy, 1);
  PegRingContext ctx(spec, world_spec, spec.skills, *policy);
  ctx.setWorld(std::make_unique<sim::World>(world_spec, 7));
  const Eigen::Vector2d centre = ctx.world().groundTruth().pose("ring").translation().head<2>();
  ctx.beginTrial(nullptr, 5);
  ctx.resetAbove(centre + offset_m);
  ctx.setTarget(centre + offset_m);
  ctx.startDescent();
  constexpr int kStepsPerTick = 10;  // the task's 100 Hz tree on the 1 ms physics step
  while (ctx.updateDescent() == DescentState::Running)
    for (int s = 0; s < kStepsPerTick; ++s) ctx.physicsStep();
  ctx.stopMotion();
  Located out;
  out.true_centre_m = centre;
  out.inserted_before = ringTruth(ctx.world().groundTruth(), *world_spec.ring).inserted;
  const double t0 = ctx.now();
  ctx.startLocate();
  while ((out.state = ctx.updateLocate()) == PegRingContext::LocateState::Running && ctx.now() < t0 + 5.0)
    for (int s = 0; s < kStepsPerTick; ++s) ctx.physicsStep();
  out.centre_m = ctx.locatedCentre();
  out.ring_moved_m = (ctx.world().groundTruth().pose("ring").translation().head<2>() - centre).norm();
  out.time_s = ctx.now() - t0;
  return out;
}

tasks::peg_ring::PegRingSpec locateSpec(std::vector<std::string> extra = {}) {
  // The paper regime's experiment (datasheet sensor, noise and drifting bias), without the robot's unknown
  // grasp and repeatability errors: with them the centre is found in the robot's belief, off the true one by
  // exactly those errors (up to 0.13 mm), which is what the labels need but not what this test measures.
  std::vector<std::string> overrides = {"policy.relabel=located_centre", "policy.type=torque_direction",
                                        "robot.repeatability_m=0", "robot.grasp_offset_m=0", "robot.grasp_tilt_rad=0"};
  overrides.insert(overrides.end(), extra.begin(), extra.end());
  return tasks::peg_ring::loadPegRingSpec(test_support::sourceDir() + "/experiments/peg_ring_paper.json", overrides);
}

// Offsets inside the region from which the descent slides into the hole (up to about 1.1 mm).
const std::vector<Eigen::Vector2d> kOffsets = {{0, 0},           {0.0006, 0},       {0, -0.0007},
                                               {0.0005, 0.0005}, {-0.0007, 0.0003}, {-0.0004, -0.0006}};

}  // namespace

TEST_CASE("guarded moves against the hole's wall find its centre within 0.05 mm", "[peg_ring][locate]") {
  const auto spec = locateSpec();
  for (const Eigen::Vector2d& offset : kOffsets) {
    INFO("offset " << offset.transpose() * 1e3 << " mm");
    const Located r = insertAndLocate(spec, offset);
    REQUIRE(r.inserted_before);
    REQUIRE(r.state == PegRingContext::LocateState::Located);
    CHECK((r.centre_m - r.true_centre_m).norm() < 5e-5);
    // The ring is free on the table (0.3 kg): the moves must be gentle enough not to shove it.
    CHECK(r.ring_moved_m < 1e-5);
  }
}

TEST_CASE("the located centre follows the wall of a wider hole", "[peg_ring][locate]") {
  // The same ring with a 40.6 mm hole: the clearance is 1.3 mm per side and the centre is found as well.
  const auto spec = locateSpec({"world.ring.inner_diameter_m=0.0406"});
  const Located r = insertAndLocate(spec, {0.0009, -0.0004});
  REQUIRE(r.inserted_before);
  REQUIRE(r.state == PegRingContext::LocateState::Located);
  CHECK((r.centre_m - r.true_centre_m).norm() < 5e-5);
}

TEST_CASE("a guarded move that meets no wall fails the locate", "[peg_ring][locate]") {
  // 0.5 mm of travel cannot reach a wall 1 mm away: the moves are stopped by the wall or by nothing.
  const auto spec = locateSpec({"motion.locate.max_travel_m=0.0005", "motion.locate.approach_m=0"});
  const Located r = insertAndLocate(spec, {0, 0});
  REQUIRE(r.inserted_before);
  CHECK(r.state == PegRingContext::LocateState::Failed);
}
