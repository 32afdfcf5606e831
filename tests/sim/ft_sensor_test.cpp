// The F/T sensor: joint feedback moved to the sensor frame, tared, sampled, noisy, filtered.
#include <catch2/catch.hpp>
#include <cmath>

#include "sim_test_support.hpp"

namespace {

using sim_test::kFreeZ;
using sim_test::with;


Eigen::Isometry3d tilted(const Eigen::Vector3d& position, double angle_rad, const Eigen::Vector3d& axis) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = Eigen::AngleAxisd(angle_rad, axis.normalized()).toRotationMatrix();
  pose.translation() = position;
  return pose;
}

}  // namespace

TEST_CASE("untared sensor reads the hanging tool weight mg in the sensor frame", "[sim][sensor]") {
  const auto spec = sim_test::pegRing({"sensor.tare=false"});
  const double mg = spec.tool.mass_kg * 9.81;
  for (const double angle : {0.0, 0.4, -0.7}) {
    sim::World world(spec, 1);
    const auto pose = tilted({0.3, 0.2, 0.3}, angle, {1, 1, 0});
    world.resetFlange(pose);
    sim_test::run(world, 0.3);
    // The tool pulls on the flange with its weight: world (0, 0, −mg), seen in the sensor frame.
    const Eigen::Vector3d expected = world.flangePose().linear().transpose() * Eigen::Vector3d(0, 0, -mg);
    const Eigen::Vector3d force = world.sensorWrench().head<3>();
    INFO("tilt " << angle << " force " << force.transpose());
    CHECK((force - expected).norm() < 0.02 * mg);
    // Weight acts on the tool's axis below the sensor, so the torque is r × F with r along −z_sensor.
    const Eigen::Vector3d r(0, 0, -0.5 * spec.tool.length_m);
    CHECK((world.sensorWrench().tail<3>() - r.cross(expected)).norm() < 0.02 * mg * 0.04 + 1e-9);
  }
}

TEST_CASE("tared sensor reads zero for a hanging tool in any orientation", "[sim][sensor]") {
  sim::World world(sim_test::pegRing(), 1);
  world.resetFlange(tilted({0.3, 0.2, 0.3}, 0.6, {0, 1, 0}));
  sim_test::run(world, 0.3);
  CHECK(world.sensorWrench().head<3>().norm() < 0.02 * 0.2 * 9.81);
}

TEST_CASE("sensor reads a known vertical push within 2 percent", "[sim][sensor]") {
  for (const double force : {2.0, 10.0, 35.0}) {
    const auto world = sim_test::pressed(sim_test::sphereOnTable(kFreeZ), force);
    const auto w = world.sensorWrench();
    INFO("push " << force << " reading " << w.transpose());
    CHECK(w[2] == Approx(force).epsilon(0.02));
    CHECK(w.head<2>().norm() < 0.02 * force);
  }
}

TEST_CASE("sensor samples at its own rate and holds between samples", "[sim][sensor]") {
  const auto spec = sim_test::sphereOnTable(with(kFreeZ, {"sensor.rate_hz=100", "sensor.force_noise_std_n=0.5"}));
  sim::World world(spec, 7);
  int changes = 0;
  sim::Wrench last = world.sensorWrench();
  for (int i = 0; i < 500; ++i) {
    world.step();
    if (world.sensorWrench() != last) ++changes;
    last = world.sensorWrench();
  }
  CHECK(changes == 50);  // 0.5 s at 100 Hz
}

TEST_CASE("sensor noise and bias have the configured statistics and the low-pass cuts variance", "[sim][sensor]") {
  // White noise of std σ through y += α (x − y) has std σ sqrt(α / (2 − α)).
  for (const double cutoff : {0.0, 50.0}) {
    const auto spec = sim_test::sphereOnTable(with(kFreeZ, {"sensor.force_noise_std_n=0.4", "sensor.torque_noise_std_nm=0.01",
                                                            "sensor.bias=[0.5,-0.3,1.0,0,0,0.02]",
                                                            "sensor.lowpass_cutoff_hz=" + std::to_string(cutoff)}));
    auto world = sim_test::pressed(spec, 10.0, 0.4);
    const int n = 4000;
    Eigen::Matrix<double, 6, 1> sum = Eigen::Matrix<double, 6, 1>::Zero(), sum2 = sum;
    for (int i = 0; i < n; ++i) {
      world.step();
      const sim::Wrench noise = world.sensorWrench() - world.trueSensorWrench();
      sum += noise;
      sum2 += noise.cwiseProduct(noise);
    }
    const Eigen::Matrix<double, 6, 1> mean = sum / n;
    const Eigen::Matrix<double, 6, 1> std_dev = (sum2 / n - mean.cwiseProduct(mean)).cwiseSqrt();
    const double alpha = cutoff > 0 ? 1 - std::exp(-2 * 3.14159265358979323846 * cutoff * 1e-3) : 1.0;
    const double gain = std::sqrt(alpha / (2 - alpha));
    INFO("cutoff " << cutoff << " mean " << mean.transpose() << " std " << std_dev.transpose());
    CHECK(mean[0] == Approx(0.5).margin(0.05));
    CHECK(mean[2] == Approx(1.0).margin(0.05));
    CHECK(mean[5] == Approx(0.02).margin(0.002));
    CHECK(std_dev[1] == Approx(0.4 * gain).epsilon(0.1));
    CHECK(std_dev[4] == Approx(0.01 * gain).epsilon(0.1));
  }
}

TEST_CASE("sensor noise is seeded from the run seed", "[sim][sensor]") {
  const auto spec = sim_test::sphereOnTable({"sensor.force_noise_std_n=0.4"});
  auto noiseAt = [&](std::uint64_t seed) {
    sim::World world(spec, seed);
    sim_test::run(world, 0.05);
    return world.sensorWrench();
  };
  CHECK(noiseAt(3) == noiseAt(3));
  CHECK(noiseAt(3) != noiseAt(4));
}

TEST_CASE("sensor bias drifts as a random walk of the configured rate", "[sim][sensor]") {
  // Hanging in free air without noise, the reading minus the true wrench is the bias alone: its increments
  // over 10 ms must have variance σ_w² · 10 ms on every axis (400 increments: ±21 % is 3 standard errors).
  const double walk_f = 0.05, walk_t = 0.002;
  const auto spec = sim_test::pegRing({"sensor.bias_walk_force_n_per_sqrt_s=" + std::to_string(walk_f),
                                       "sensor.bias_walk_torque_nm_per_sqrt_s=" + std::to_string(walk_t),
                                       "sensor.bias=[0.1,0,0,0,0,0]"});
  sim::World world(spec, 5);
  world.resetFlange(tilted({0.3, 0.2, 0.3}, 0.0, {0, 0, 1}));
  sim_test::run(world, 0.3);  // at rest: the held sample and the true wrench of a step agree
  constexpr int kBlocks = 400, kSteps = 10;
  Eigen::Matrix<double, 6, 1> previous = world.sensorWrench() - world.trueSensorWrench(), sum_sq;
  sum_sq.setZero();
  for (int b = 0; b < kBlocks; ++b) {
    for (int s = 0; s < kSteps; ++s) world.step();
    const Eigen::Matrix<double, 6, 1> bias = world.sensorWrench() - world.trueSensorWrench();
    sum_sq += (bias - previous).cwiseAbs2();
    previous = bias;
  }
  const double lag_s = kSteps * spec.dt_s;
  for (int i = 0; i < 6; ++i) {
    const double expected = std::pow(i < 3 ? walk_f : walk_t, 2) * lag_s;
    INFO("axis " << i);
    CHECK(sum_sq[i] / kBlocks == Approx(expected).epsilon(0.21));
  }
  // Off, the bias is the configured constant.
  sim::World still(sim_test::pegRing({"sensor.bias=[0.1,0,0,0,0,0]"}), 5);
  sim_test::run(still, 0.2);
  CHECK((still.sensorWrench() - still.trueSensorWrench() - (Eigen::Matrix<double, 6, 1>() << 0.1, 0, 0, 0, 0, 0).finished())
            .norm() < 1e-12);
}
