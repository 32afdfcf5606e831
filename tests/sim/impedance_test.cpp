// The impedance-controlled flange: static deflection K⁻¹ F per axis, gravity compensation,
// feed-forward, force and drag disturbances (also from files), blow-up detection.
#include <catch2/catch.hpp>
#include <cmath>

#include "sim/disturbance_profile.hpp"
#include "sim_test_support.hpp"
#include "support/temp_dir.hpp"

namespace {

// Flange in free space, well above the table.
sim::World freeWorld(const std::vector<std::string>& overrides = {}) {
  auto o = overrides;
  o.push_back("flange.start_position_m=[0.5,0,0.3]");
  return sim::World(sim_test::pegRing(o), 1);
}

}  // namespace

TEST_CASE("gravity compensated flange holds its set point", "[sim][impedance]") {
  auto world = freeWorld();
  const Eigen::Vector3d start = world.flangePose().translation();
  sim_test::run(world, 1.0);
  CHECK((world.flangePose().translation() - start).norm() < 1e-5);
}

TEST_CASE("without gravity compensation the flange sags by the weight over k", "[sim][impedance]") {
  auto world = freeWorld({"impedance.gravity_compensation=false"});
  const Eigen::Vector3d start = world.flangePose().translation();
  sim_test::run(world, 1.5);
  const double weight = (world.spec().flange.mass_kg + world.spec().tool.mass_kg) * 9.81;
  CHECK(start.z() - world.flangePose().translation().z() == Approx(weight / 5000).epsilon(0.02));
}

TEST_CASE("a constant push deflects each axis by F over its own stiffness", "[sim][impedance]") {
  auto world = freeWorld({"impedance.stiffness_n_per_m=[2000,5000,8000]"});
  const Eigen::Vector3d start = world.flangePose().translation();
  sim::Disturbance push;
  push.start_s = 0;
  push.duration_s = 10;
  push.force_n = Eigen::Vector3d(6, -10, 12);
  world.addDisturbance(push);
  sim_test::run(world, 1.5);
  const Eigen::Vector3d d = world.flangePose().translation() - start;
  CHECK(d.x() == Approx(6.0 / 2000).epsilon(0.02));
  CHECK(d.y() == Approx(-10.0 / 5000).epsilon(0.02));
  CHECK(d.z() == Approx(12.0 / 8000).epsilon(0.02));
}

TEST_CASE("a torque push turns the flange by tau over its rotational stiffness", "[sim][impedance]") {
  auto world = freeWorld({"impedance.stiffness_nm_per_rad=[100,200,50]"});
  sim::Disturbance push;
  push.duration_s = 10;
  push.torque_nm = Eigen::Vector3d(0.5, 0, 0);
  world.addDisturbance(push);
  sim_test::run(world, 1.0);
  const Eigen::AngleAxisd turn(world.flangePose().linear());
  CHECK((turn.angle() * turn.axis()).x() == Approx(0.5 / 100).epsilon(0.03));
  // Rotation about z uses its own stiffness.
  auto world_z = freeWorld({"impedance.stiffness_nm_per_rad=[100,200,50]"});
  push.torque_nm = Eigen::Vector3d(0, 0, 0.2);
  world_z.addDisturbance(push);
  sim_test::run(world_z, 1.0);
  const Eigen::AngleAxisd turn_z(world_z.flangePose().linear());
  CHECK((turn_z.angle() * turn_z.axis()).z() == Approx(0.2 / 50).epsilon(0.03));
}

TEST_CASE("feed-forward force adds to the impedance law", "[sim][impedance]") {
  auto world = freeWorld();
  const Eigen::Vector3d start = world.flangePose().translation();
  sim::Wrench ff = sim::Wrench::Zero();
  ff[1] = 7.5;
  world.commandFeedforward(ff);
  sim_test::run(world, 1.5);
  CHECK(world.flangePose().translation().y() - start.y() == Approx(7.5 / 5000).epsilon(0.02));
}

TEST_CASE("a push is felt only inside its window", "[sim][impedance]") {
  auto world = freeWorld();
  const double y0 = world.flangePose().translation().y();
  sim::Disturbance push;
  push.start_s = 0.5;
  push.duration_s = 0.5;
  push.force_n = Eigen::Vector3d(0, 10, 0);
  world.addDisturbance(push);
  sim_test::run(world, 0.45);
  CHECK(std::abs(world.flangePose().translation().y() - y0) < 1e-6);
  sim_test::run(world, 0.5);
  CHECK(world.flangePose().translation().y() - y0 == Approx(10.0 / 5000).epsilon(0.05));
  sim_test::run(world, 1.0);
  CHECK(std::abs(world.flangePose().translation().y() - y0) < 2e-5);
}

TEST_CASE("a drag moves the flange towards the displacement against its impedance", "[sim][impedance]") {
  test_support::TempDir dir;
  const auto path = dir.write("drag.json", R"({"kind": "disturbances", "events": [
    {"type": "drag", "start_s": 0.1, "duration_s": 1.0, "displacement_m": [0.05, 0, 0], "stiffness_n_per_m": 20000}]})");
  auto world = freeWorld();
  const double x0 = world.flangePose().translation().x();
  for (const auto& d : sim::loadDisturbanceProfile(path)) world.addDisturbance(d);
  sim_test::run(world, 1.05);
  // Hand spring and impedance in series with the hand at x0 + 0.05 · (0.95 s / 1 s).
  const double hand = 0.05 * 0.95;
  CHECK(world.flangePose().translation().x() - x0 == Approx(hand * 20000 / 25000).epsilon(0.05));
  sim_test::run(world, 1.0);  // released: back to the set point
  CHECK(std::abs(world.flangePose().translation().x() - x0) < 1e-4);
}

TEST_CASE("disturbance files with bad content give errors naming the key", "[sim][impedance]") {
  test_support::TempDir dir;
  const auto bad_type = dir.write("a.json", R"({"kind": "disturbances", "events": [{"type": "shove", "start_s": 0, "duration_s": 1}]})");
  CHECK_THROWS_WITH(sim::loadDisturbanceProfile(bad_type), Catch::Contains("events[0].type"));
  const auto typo = dir.write("b.json", R"({"kind": "disturbances", "events": [{"type": "force", "start_s": 0, "duration_s": 1, "force_n": [0,0,1], "forse": 1}]})");
  CHECK_THROWS_WITH(sim::loadDisturbanceProfile(typo), Catch::Contains("forse"));
  const auto negative = dir.write("c.json", R"({"kind": "disturbances", "events": [{"type": "force", "start_s": 0, "duration_s": -1, "force_n": [0,0,1]}]})");
  CHECK_THROWS_WITH(sim::loadDisturbanceProfile(negative), Catch::Contains("duration_s"));
}

TEST_CASE("a physics blow-up is a typed error and not a crash", "[sim][impedance]") {
  {
    auto world = freeWorld();
    Eigen::Isometry3d target = world.flangePose();
    target.translation().x() = std::nan("");
    world.commandFlangePose(target);
    CHECK_THROWS_AS(world.step(), sim::PhysicsError);
  }
  {
    auto world = freeWorld({"safety.max_speed_m_per_s=0.5"});
    sim::Disturbance shove;
    shove.duration_s = 1;
    shove.force_n = Eigen::Vector3d(0, 0, 2000);
    world.addDisturbance(shove);
    CHECK_THROWS_AS(sim_test::run(world, 1.0), sim::PhysicsError);
  }
}
