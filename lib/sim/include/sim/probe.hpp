#pragma once
// One straight descent of the peg at a lateral offset from the ring's true axis: the physics check
// behind `harness probe` and the clearance proof. The motion comes from WorldSpec::probe.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "sim/world.hpp"

namespace sim {

struct ProbeResult {
  bool inserted = false;             ///< ground truth at the end of the settle (tip ring.insertion_depth_m deep in the hole)
  double insertion_depth_m = 0;      ///< tip below the ring's top face (< 0: above)
  Wrench wrench = Wrench::Zero();    ///< sensor reading at the end (sensor frame, tared)
  Wrench peak_wrench = Wrench::Zero();  ///< the sample with the largest force norm
  double contact_time_s = -1;        ///< sim time of the first tool contact (−1: none)
  double ring_shift_m = 0;           ///< how far the probe pushed the ring
  long long steps = 0;
  double wall_s = 0;
  double steps_per_second = 0;
};

/// Places the flange above the ring's true axis + `offset_m` (world x, y), tool pointing down,
/// `approach_height_m` above the top face; lowers the set point at `descent_speed_m_per_s` to
/// `press_depth_m` below the top face; holds it for `settle_s`. Throws PhysicsError on a blow-up
/// and std::invalid_argument if the world has no ring or the tool is not a peg.
ProbeResult runProbe(const WorldSpec& spec, std::uint64_t seed, const Eigen::Vector2d& offset_m);

/// `count` offsets uniform in area over the annulus r_min ≤ |offset| ≤ r_max (radius sqrt(U(r_min², r_max²)),
/// direction uniform on the circle), drawn from `seed` (common::Random, radius then direction per probe). The same
/// seed gives the same offsets. Throws std::invalid_argument unless 0 ≤ r_min ≤ r_max and count ≥ 1.
std::vector<Eigen::Vector2d> probeGrid(double r_min_m, double r_max_m, int count, std::uint64_t seed);

}  // namespace sim
