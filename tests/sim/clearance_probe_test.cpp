// The effective clearance of the peg–ring scene: with 1 mm radial clearance (38 mm peg, 40 mm hole)
// the peg must go in at offsets up to 0.8 mm and land on the ring from 1.2 mm, in every direction.
// This is what proves the collision margins and the ring's polygonal hole are small enough.
#include <catch2/catch.hpp>
#include <cmath>

#include "sim/probe.hpp"
#include "sim_test_support.hpp"

namespace {

using sim_test::kPi;


void sweep(const sim::WorldSpec& spec) {
  for (int k = 0; k < 8; ++k) {
    const double a = k * kPi / 4;
    const Eigen::Vector2d dir(std::cos(a), std::sin(a));
    const auto in = sim::runProbe(spec, 1, 0.0008 * dir);
    const auto out = sim::runProbe(spec, 1, 0.0012 * dir);
    INFO("direction " << k * 45 << " deg: depth at 0.8 mm " << in.insertion_depth_m << ", at 1.2 mm "
                      << out.insertion_depth_m);
    CHECK(in.inserted);
    CHECK_FALSE(out.inserted);
    // Landing means resting on the top face, not stuck part-way in.
    CHECK(out.insertion_depth_m < 0.0005);
    CHECK(out.ring_shift_m < 0.001);
  }
}

}  // namespace

TEST_CASE("clearance probe sweep: inserts at 0.8 mm and lands at 1.2 mm in 8 directions", "[sim][probe]") {
  sweep(sim_test::pegRing());
}

TEST_CASE("clearance probe sweep holds for the rigid and Hunt-Crossley contact models", "[sim][probe]") {
  sweep(sim_test::pegRing({"contact.model=rigid"}));
  sweep(sim_test::pegRing({"contact.model=hunt_crossley"}));
}

TEST_CASE("probe wrench points from the contact towards the ring axis", "[sim][probe]") {
  // Landing on the rim at offset d: the ring pushes up (fz > 0) on the peg's edge on the side of d
  // (r = 19 mm · d̂ from the axis), so the sensor reads τ = r × F ∝ d̂ × ẑ.
  const auto spec = sim_test::pegRing();
  for (int k = 0; k < 8; ++k) {
    const double a = k * kPi / 4;
    const Eigen::Vector2d dir(std::cos(a), std::sin(a));
    const auto r = sim::runProbe(spec, 1, 0.003 * dir);
    REQUIRE_FALSE(r.inserted);
    CHECK(r.wrench[2] > 5.0);
    const Eigen::Vector3d expected = Eigen::Vector3d(dir.x(), dir.y(), 0).cross(Eigen::Vector3d::UnitZ());
    const Eigen::Vector3d torque = r.wrench.tail<3>();
    INFO("direction " << k * 45 << " deg torque " << torque.transpose());
    CHECK(torque.head<2>().normalized().dot(expected.head<2>().normalized()) > 0.95);
  }
}

TEST_CASE("a chamfer widens the capture range of the hole", "[sim][probe]") {
  // 1.5 mm off: beyond the 1 mm clearance, so the plain ring stops the peg; a 2 mm chamfer guides it in.
  const Eigen::Vector2d offset(0.0, -0.0015);
  CHECK_FALSE(sim::runProbe(sim_test::pegRing(), 1, offset).inserted);
  CHECK(sim::runProbe(sim_test::pegRing({"ring.chamfer_m=0.002"}), 1, offset).inserted);
}
