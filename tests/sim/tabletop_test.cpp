// The tabletop world: seeded scatter of small parts, a flat wiper pressing on the table.
#include <catch2/catch.hpp>

#include "sim_test_support.hpp"

namespace {
sim::WorldSpec tabletop() { return sim::loadWorldSpec(sim_test::worldPath("tabletop.json")); }
}

TEST_CASE("tabletop parts lie in their region and differ with the seed", "[sim][tabletop]") {
  const auto spec = tabletop();
  const auto& p = *spec.parts;
  REQUIRE(p.count >= 20);
  sim::World a(spec, 11), b(spec, 11), c(spec, 12);
  const auto parts_a = a.groundTruth().positions("part");
  REQUIRE(static_cast<int>(parts_a.size()) == p.count);
  for (const auto& x : parts_a) {
    CHECK(x.x() >= p.region_min_m.x());
    CHECK(x.x() <= p.region_max_m.x());
    CHECK(x.y() >= p.region_min_m.y());
    CHECK(x.y() <= p.region_max_m.y());
  }
  CHECK(parts_a == b.groundTruth().positions("part"));
  CHECK(parts_a != c.groundTruth().positions("part"));
}

TEST_CASE("tabletop parts come to rest on the table without overlapping", "[sim][tabletop]") {
  const auto spec = tabletop();
  sim::World world(spec, 5);
  sim_test::run(world, 0.5);
  const auto truth = world.groundTruth();
  for (const auto& x : truth.positions("part")) CHECK(x.z() == Approx(0.5 * spec.parts->size_m.z()).margin(2e-4));
  CHECK(truth.max_penetration_m < 1e-3);
}

TEST_CASE("the wiper pressed on the table reads the press force and pushes a part", "[sim][tabletop]") {
  auto spec = tabletop();
  spec.sensor.force_noise_std_n = 0;
  spec.sensor.torque_noise_std_nm = 0;
  spec.parts->count = 1;
  spec.parts->region_min_m = {0.499, -0.101};
  spec.parts->region_max_m = {0.501, -0.099};
  sim::World world(spec, 1);
  // Lower the wiper pad onto the table at y = −0.2 and press 10 N through a set point below it.
  Eigen::Isometry3d target = Eigen::Isometry3d::Identity();
  const double pad = spec.tool.size_m.z();
  target.translation() << 0.5, -0.2, pad - 10.0 / spec.impedance.stiffness_n_per_m.z();
  Eigen::Isometry3d above = target;
  above.translation().z() = pad + 0.003;
  world.resetFlange(above);
  world.commandFlangePose(target);
  sim_test::run(world, 0.5);
  CHECK(world.sensorWrench()[2] == Approx(10.0).epsilon(0.03));
  // Wipe through the part along +y at 0.1 m/s.
  const Eigen::Vector3d part0 = world.groundTruth().positions("part")[0];
  for (int i = 0; i < 2000; ++i) {
    target.translation().y() = -0.2 + 0.0001 * i;
    world.commandFlangePose(target);
    world.step();
  }
  const Eigen::Vector3d part1 = world.groundTruth().positions("part")[0];
  CHECK(part1.y() - part0.y() > 0.02);
}
