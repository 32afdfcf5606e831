#include "sim/probe.hpp"

#include <chrono>
#include <cmath>
#include <stdexcept>

#include "common/random.hpp"

namespace sim {

ProbeResult runProbe(const WorldSpec& spec, std::uint64_t seed, const Eigen::Vector2d& offset_m) {
  if (!spec.ring || spec.tool.type != ToolShape::cylinder)
    throw std::invalid_argument("probe needs a world with a ring and a peg tool (" + spec.source + ")");
  const auto start_wall = std::chrono::steady_clock::now();
  World world(spec, seed);
  const ProbeSpec& p = spec.probe;
  const Eigen::Isometry3d ring0 = world.groundTruth().pose("ring");
  const double tool_length = -world.flangeToToolTip().translation().z();
  const Eigen::Vector3d above = ring0.translation() + Eigen::Vector3d(offset_m.x(), offset_m.y(), 0);

  Eigen::Isometry3d flange = Eigen::Isometry3d::Identity();
  flange.translation() = above + Eigen::Vector3d(0, 0, tool_length + p.approach_height_m);
  world.resetFlange(flange);
  const double travel_m = p.approach_height_m + p.press_depth_m;
  const double descent_s = travel_m / p.descent_speed_m_per_s;
  const long long total_steps = std::llround((descent_s + p.settle_s) / spec.dt_s);

  ProbeResult result;
  double peak_force = -1;
  const double z0 = flange.translation().z();
  for (long long i = 0; i < total_steps; ++i) {
    const double t = world.time_s() + spec.dt_s;
    Eigen::Isometry3d target = flange;
    target.translation().z() = z0 - std::min(travel_m, p.descent_speed_m_per_s * t);
    world.commandFlangePose(target);
    world.step();
    const Wrench w = world.sensorWrench();
    if (w.head<3>().norm() > peak_force) {
      peak_force = w.head<3>().norm();
      result.peak_wrench = w;
    }
    if (result.contact_time_s < 0 && world.toolInContact()) result.contact_time_s = world.time_s();
  }
  const GroundTruth truth = world.groundTruth();
  const Eigen::Isometry3d& ring = truth.pose("ring");
  const Eigen::Vector3d tip_in_ring = ring.inverse() * truth.tool_tip_pose.translation();
  result.insertion_depth_m = -tip_in_ring.z();
  result.inserted = result.insertion_depth_m >= spec.ring->insertion_depth_m &&
                    tip_in_ring.head<2>().norm() < 0.5 * spec.ring->inner_diameter_m;
  result.wrench = world.sensorWrench();
  result.ring_shift_m = (ring.translation() - ring0.translation()).norm();
  result.steps = world.stepCount();
  result.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_wall).count();
  result.steps_per_second = result.wall_s > 0 ? static_cast<double>(result.steps) / result.wall_s : 0;
  return result;
}

std::vector<Eigen::Vector2d> probeGrid(double r_min_m, double r_max_m, int count, std::uint64_t seed) {
  if (!(r_min_m >= 0 && r_max_m >= r_min_m && std::isfinite(r_max_m)) || count < 1)
    throw std::invalid_argument("probe grid needs 0 <= r_min <= r_max and at least one probe");
  common::Random rng(seed);
  std::vector<Eigen::Vector2d> offsets;
  offsets.reserve(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) {
    const double r = std::sqrt(r_min_m * r_min_m + rng.uniform() * (r_max_m * r_max_m - r_min_m * r_min_m));
    offsets.push_back(r * rng.unitCircle());
  }
  return offsets;
}

}  // namespace sim
