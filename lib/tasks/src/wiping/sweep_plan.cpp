#include "tasks/wiping/sweep_plan.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tasks::wiping {

SweepFrame SweepFrame::fromCleaning(const CleaningSpec& cleaning) {
  SweepFrame f;
  f.origin_m = cleaning.start_m;
  const Eigen::Vector2d d = cleaning.end_m - cleaning.start_m;
  f.length_m = d.norm();
  f.along = d / f.length_m;
  f.lateral = Eigen::Vector2d(-f.along.y(), f.along.x());
  return f;
}

Eigen::Vector2d SweepFrame::toSweep(const Eigen::Vector2d& xy_m) const {
  const Eigen::Vector2d r = xy_m - origin_m;
  return {r.dot(along), r.dot(lateral)};
}

Eigen::Vector2d SweepFrame::toWorld(const Eigen::Vector2d& sweep_m) const {
  return origin_m + sweep_m.x() * along + sweep_m.y() * lateral;
}

double SweepFrame::padYaw_rad() const { return std::atan2(lateral.y(), lateral.x()); }

bool onTable(const SceneGeometry& scene, const Eigen::Vector3d& part_m) {
  return part_m.z() > scene.table_top_z_m && part_m.x() >= scene.table_min_m.x() &&
         part_m.x() <= scene.table_max_m.x() && part_m.y() >= scene.table_min_m.y() &&
         part_m.y() <= scene.table_max_m.y();
}

bool inEndZone(const SweepFrame& frame, const SceneGeometry& scene, const Eigen::Vector3d& part_m) {
  return onTable(scene, part_m) && frame.toSweep(part_m.head<2>()).x() >= frame.length_m;
}

int partsInEndZone(const SweepFrame& frame, const SceneGeometry& scene, const std::vector<Eigen::Vector3d>& parts_m) {
  return static_cast<int>(std::count_if(parts_m.begin(), parts_m.end(),
                                        [&](const Eigen::Vector3d& p) { return inEndZone(frame, scene, p); }));
}

StrokePlan planStroke(const SweepFrame& frame, const SceneGeometry& scene, const CleaningSpec& cleaning,
                      const std::vector<Eigen::Vector3d>& parts_m) {
  std::vector<Eigen::Vector2d> dirty;  // sweep coordinates of reachable parts short of the end line
  for (const auto& p : parts_m)
    if (onTable(scene, p) && !inEndZone(frame, scene, p)) dirty.push_back(frame.toSweep(p.head<2>()));
  StrokePlan plan;
  if (dirty.empty()) return plan;

  // Interval stabbing: the best band of width w has a part on its lower edge.
  const double band = std::max(scene.pad_width_m - scene.part_size_m, 0.5 * scene.pad_width_m);
  int best = -1;
  double best_low = 0;
  for (const auto& q : dirty) {
    const double low = q.y();
    const int n = static_cast<int>(std::count_if(dirty.begin(), dirty.end(), [&](const Eigen::Vector2d& o) {
      return o.y() >= low - 1e-12 && o.y() <= low + band;
    }));
    if (n > best || (n == best && low < best_low)) {
      best = n;
      best_low = low;
    }
  }
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const auto& q : dirty)
    if (q.y() >= best_low - 1e-12 && q.y() <= best_low + band) {
      lo = std::min(lo, q.y());
      hi = std::max(hi, q.y());
    }
  plan.lateral_m = 0.5 * (lo + hi);
  plan.parts_in_lane = best;

  // Land behind every part the pad's footprint would touch, never on one.
  const double reach = 0.5 * scene.pad_width_m + 0.5 * std::sqrt(2.0) * scene.part_size_m;
  double rearmost = frame.length_m;
  for (const auto& q : dirty)
    if (std::abs(q.y() - plan.lateral_m) < reach) rearmost = std::min(rearmost, q.x());
  const double setback = 0.5 * scene.pad_depth_m + 0.5 * std::sqrt(2.0) * scene.part_size_m + cleaning.start_clearance_m;
  const double end_a = frame.length_m + cleaning.overshoot_m;
  const double start_a = std::min(rearmost - setback, end_a - scene.pad_depth_m);
  plan.start_xy_m = frame.toWorld({start_a, plan.lateral_m});
  plan.end_xy_m = frame.toWorld({end_a, plan.lateral_m});
  plan.valid = true;
  return plan;
}

}  // namespace tasks::wiping
