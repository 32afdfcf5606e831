#pragma once
// The geometry of a sweep and the "perception" that plans the next stroke. Perception reads the part
// positions from the world's ground truth (sim::GroundTruth::positions("part")): the paper's camera is
// not simulated, and the results say so.
//
// Sweep frame (table plane): a = (p - start)·u along the sweep, l = (p - start)·w lateral, with
// u = (end - start)/|end - start| and w = z × u. A part is in the end zone when a >= L = |end - start|
// and it still lies on the table.
#include <Eigen/Core>
#include <vector>

#include "tasks/wiping/spec.hpp"

namespace tasks::wiping {

struct SweepFrame {
  Eigen::Vector2d origin_m = Eigen::Vector2d::Zero();
  Eigen::Vector2d along = Eigen::Vector2d::UnitX();
  Eigen::Vector2d lateral = Eigen::Vector2d::UnitY();
  double length_m = 0;  ///< L: the end line's along-coordinate

  static SweepFrame fromCleaning(const CleaningSpec& cleaning);
  /// (along, lateral) coordinates of a world point (x, y).
  Eigen::Vector2d toSweep(const Eigen::Vector2d& xy_m) const;
  Eigen::Vector2d toWorld(const Eigen::Vector2d& sweep_m) const;
  /// Yaw (rad) of a pad whose long side (its x axis) lies across the sweep.
  double padYaw_rad() const;
};

/// What the planner knows of the scene: the table top and the pad and part sizes (static layout).
struct SceneGeometry {
  double table_top_z_m = 0;
  Eigen::Vector2d table_min_m{0, -0.5}, table_max_m{1, 0.5};
  double pad_width_m = 0.10;  ///< across the sweep
  double pad_depth_m = 0.04;  ///< along the sweep
  double part_size_m = 0.015; ///< edge of a part (cube)
};

/// A part counts as on the table while its centre is above the top face and inside its outline.
bool onTable(const SceneGeometry& scene, const Eigen::Vector3d& part_m);
bool inEndZone(const SweepFrame& frame, const SceneGeometry& scene, const Eigen::Vector3d& part_m);
int partsInEndZone(const SweepFrame& frame, const SceneGeometry& scene, const std::vector<Eigen::Vector3d>& parts_m);

/// One stroke: the pad centre slides from `start_xy_m` to `end_xy_m` on the table.
struct StrokePlan {
  Eigen::Vector2d start_xy_m = Eigen::Vector2d::Zero();
  Eigen::Vector2d end_xy_m = Eigen::Vector2d::Zero();
  double lateral_m = 0;  ///< the lane's centre in the sweep frame
  int parts_in_lane = 0; ///< dirty parts the pad covers
  bool valid = false;    ///< false: no reachable dirty part
};

/// The lane (a band of the pad's width along the sweep) that covers the most dirty parts; ties go
/// to the smaller lateral coordinate. The stroke starts `start_clearance_m` behind the rearmost part
/// under the band (so the pad never lands on one) and ends `overshoot_m` past the end line. Parts
/// off the table are unreachable and ignored.
StrokePlan planStroke(const SweepFrame& frame, const SceneGeometry& scene, const CleaningSpec& cleaning,
                      const std::vector<Eigen::Vector3d>& parts_m);

}  // namespace tasks::wiping
