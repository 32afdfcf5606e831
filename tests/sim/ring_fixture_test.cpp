// ring.clamped: a fixtured ring is a static body that no load on the peg moves; a free ring slides on the
// table when the peg shoves it, and the impedance spring decides where it stops.
#include <catch2/catch.hpp>

#include "sim_test_support.hpp"

namespace {

constexpr double kShove_n = 30.0;

struct Shove {
  double ring_moved_m = 0;  ///< ring centre, before the shove to after it, in the table plane
  double peg_offset_m = 0;  ///< peg axis from the ring's axis at the end, in the table plane
};

// Lowers the peg 10 mm into the hole at its centre (the clearance is 1 mm all round), then pushes the flange
// along +x with a feed-forward force on top of the impedance, which holds the commanded pose.
Shove shove(bool clamped) {
  sim::World world(sim_test::pegRing({std::string("ring.clamped=") + (clamped ? "true" : "false")}), 1);
  const Eigen::Vector3d ring_start = world.groundTruth().pose("ring").translation();
  const Eigen::Isometry3d start = world.flangePose();
  Eigen::Isometry3d inside = start;
  // tip 10 mm below the ring's top face, on its axis
  inside.translation() += Eigen::Vector3d(ring_start.x(), ring_start.y(), ring_start.z() - 0.010) -
                          world.toolTipPose().translation();
  const int steps = 1500;  // 1.5 s at 1 ms: about 9 cm/s, no hard landing
  for (int i = 1; i <= steps; ++i) {
    Eigen::Isometry3d target = start;
    const double s = static_cast<double>(i) / steps;
    target.translation() = (1 - s) * start.translation() + s * inside.translation();
    world.commandFlangePose(target);
    world.step();
  }
  sim_test::run(world, 0.3);
  const Eigen::Vector3d ring_before = world.groundTruth().pose("ring").translation();
  const sim::GroundTruth truth = world.groundTruth();
  REQUIRE(-(truth.pose("ring").inverse() * truth.tool_tip_pose.translation()).z() > 0.008);  // the tip's depth
  sim::Wrench push = sim::Wrench::Zero();
  push[0] = kShove_n;
  world.commandFeedforward(push);
  sim_test::run(world, 0.6);
  const Eigen::Vector3d ring_after = world.groundTruth().pose("ring").translation();
  Shove out;
  out.ring_moved_m = (ring_after - ring_before).head<2>().norm();
  out.peg_offset_m = (world.toolTipPose().translation() - ring_after).head<2>().norm();
  return out;
}

}  // namespace

TEST_CASE("a clamped ring does not move under a 30 N shove and holds the peg within its clearance", "[sim][ring]") {
  const Shove s = shove(true);
  CHECK(s.ring_moved_m == 0.0);  // static: not integrated at all
  // The wall stops the tip near the 1 mm radial clearance: a little short of it, as the 32-sided bore's flats
  // sit 0.95 mm away and the peg tilts in the rotational impedance; past it by the contact's give at ≈ 25 N
  // (30 N less the impedance spring over the clearance) and 4e5 N/m, about 0.06 mm.
  CHECK(s.peg_offset_m > 0.0008);
  CHECK(s.peg_offset_m < 0.0011);
}

TEST_CASE("a free ring slides under the same shove until the impedance spring balances the push", "[sim][ring]") {
  const Shove s = shove(false);
  // The ring's table friction is about 0.15 × 0.3 kg × g ≈ 0.4 N, so the stop is where the 5000 N/m spring
  // takes the 30 N: the flange 6 mm from its commanded pose, the ring shoved about 5 mm (less the clearance).
  CHECK(s.ring_moved_m > 0.003);
  CHECK(s.ring_moved_m < 0.0065);
}

TEST_CASE("ring.clamped is read from the world file and must be a boolean", "[sim][spec]") {
  CHECK_FALSE(sim_test::pegRing().ring->clamped);
  CHECK(sim_test::pegRing({"ring.clamped=true"}).ring->clamped);
  common::Json doc = sim_test::worldJson("peg_ring.json");
  doc["ring"]["clamped"] = "yes";
  try {
    (void)sim::parseWorldSpec(doc, "w.json");
    FAIL("a string was accepted as ring.clamped");
  } catch (const std::exception& e) {
    CHECK_THAT(e.what(), Catch::Matchers::Contains("ring.clamped"));
  }
}
