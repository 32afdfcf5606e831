#include "tasks/peg_ring/search_policies.hpp"

#include <cmath>

namespace tasks::peg_ring {

Eigen::Vector2d spiralOffset(int k, double pitch_m, double step_m) {
  if (k <= 0) return Eigen::Vector2d::Zero();
  const double b = pitch_m / (2 * M_PI);
  const double s = k * step_m;
  const auto arc = [b](double th) { return 0.5 * b * (th * std::sqrt(1 + th * th) + std::asinh(th)); };
  double th = std::sqrt(2 * s / b);  // s ≈ bθ²/2 for large θ: a start on the convex side of s(θ)
  for (int i = 0; i < 60; ++i) {
    const double f = arc(th) - s;
    const double step = f / (b * std::sqrt(1 + th * th));
    th -= step;
    if (std::abs(step) < 1e-14 * std::max(1.0, th)) break;
  }
  return b * th * Eigen::Vector2d(std::cos(th), std::sin(th));
}

SpiralPolicy::SpiralPolicy(const PolicySpec& spec) : spec_(spec) {}

void SpiralPolicy::beginInsertion(const Eigen::Vector2d& start_point_m) {
  centre_m_ = start_point_m;
  k_ = 0;
}

Eigen::Vector2d SpiralPolicy::nextPoint(const AttemptObservation&, int) {
  ++k_;
  Eigen::Vector2d offset = spiralOffset(k_, spec_.spiral_pitch_m, spec_.spiral_step_m);
  if (offset.norm() > spec_.search_radius_m + spec_.spiral_pitch_m) {  // covered the disk: start over
    k_ = 1;
    offset = spiralOffset(k_, spec_.spiral_pitch_m, spec_.spiral_step_m);
  }
  return centre_m_ + offset;
}

RandomPolicy::RandomPolicy(const PolicySpec& spec, std::uint64_t seed) : spec_(spec), rng_(seed) {}

Eigen::Vector2d RandomPolicy::nextPoint(const AttemptObservation&, int) {
  return centre_m_ + rng_.inDisk(spec_.search_radius_m);
}

}  // namespace tasks::peg_ring
