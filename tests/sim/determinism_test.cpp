// Same spec + same seed ⇒ bit-identical trajectories; worlds do not share state.
#include <catch2/catch.hpp>

#include "sim_test_support.hpp"

namespace {

std::vector<double> trajectory(const sim::WorldSpec& spec, std::uint64_t seed) {
  sim::World world(spec, seed);
  Eigen::Isometry3d target = world.groundTruth().pose("ring");
  target.translation() += Eigen::Vector3d(0.002, -0.001, 0.09);
  world.resetFlange(target);
  sim::Disturbance push;
  push.start_s = 0.15;
  push.duration_s = 0.05;
  push.force_n = Eigen::Vector3d(3, 0, 0);
  world.addDisturbance(push);
  std::vector<double> out;
  for (int i = 0; i < 400; ++i) {
    target.translation().z() -= 3e-5;  // from 10 mm above the top: lands 2.2 mm off after 0.33 s and presses
    world.commandFlangePose(target);
    world.step();
    const sim::Wrench w = world.sensorWrench();
    const Eigen::Vector3d x = world.toolTipPose().translation();
    out.insert(out.end(), {x.x(), x.y(), x.z(), w[0], w[1], w[2], w[3], w[4], w[5]});
  }
  return out;
}

}  // namespace

TEST_CASE("same spec and seed give bit-identical trajectories", "[sim][determinism]") {
  for (const char* model : {"rigid", "linear", "hunt_crossley"}) {
    const auto spec = sim_test::pegRing({std::string("contact.model=") + model, "sensor.force_noise_std_n=0.2",
                                         "ring.position_jitter_m=0.002"});
    const auto a = trajectory(spec, 42);
    sim::World interleaved(spec, 7);  // another live world must not leak into this one
    interleaved.step();
    const auto b = trajectory(spec, 42);
    INFO("model " << model);
    REQUIRE(a[a.size() - 4] > 1.0);  // the last sample presses on the ring (f_z): the face patch is in play
    CHECK(a == b);  // exact equality: bit for bit
    CHECK(a != trajectory(spec, 43));
  }
}

TEST_CASE("ring jitter moves the true pose away from the nominal pose by at most the jitter", "[sim][determinism]") {
  const auto spec = sim_test::pegRing({"ring.position_jitter_m=0.003"});
  const Eigen::Vector3d nominal = sim::nominalRingPose(spec).translation();
  bool moved = false;
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    const sim::World world(spec, seed);
    const Eigen::Vector3d d = world.groundTruth().pose("ring").translation() - nominal;
    CHECK(std::abs(d.x()) <= 0.003);
    CHECK(std::abs(d.y()) <= 0.003);
    CHECK(std::abs(d.z()) < 1e-9);
    moved = moved || d.norm() > 1e-4;
  }
  CHECK(moved);
}
