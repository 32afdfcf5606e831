#include "camera_parse.hpp"

#include <algorithm>
#include <cmath>

#include "sim/depth_image.hpp"

namespace sim {
namespace detail {

CameraSpec parseCameraSpec(const common::JsonReader& r) {
  CameraSpec c;
  c.width_px = static_cast<int>(r.integerInRange("width_px", 2, 4096, c.width_px));
  // A 4:3 image unless the height is given: one key then sets the resolution (sweeps).
  const long long four_by_three = std::max(2L, std::lround(0.75 * c.width_px));
  c.height_px = static_cast<int>(r.integerInRange("height_px", 2, 4096, four_by_three));
  c.horizontal_fov_rad = r.inRange("horizontal_fov_rad", 0.01, 3.0, c.horizontal_fov_rad);
  c.position_m = r.vector("position_m", 3, c.position_m);
  c.look_at_m = r.vector("look_at_m", 3, c.look_at_m);
  c.up_hint = r.vector("up_hint", 3, c.up_hint);
  const Eigen::Vector3d axis = c.look_at_m - c.position_m;
  if (axis.norm() < 1e-6) throw r.error("look_at_m", "must differ from position_m");
  if (axis.normalized().cross(c.up_hint).norm() < 1e-3)
    throw r.error("up_hint", "must not be parallel to the optical axis (look_at_m - position_m)");
  c.rate_hz = r.inRange("rate_hz", 0.01, 1000.0, c.rate_hz);
  c.min_range_m = r.inRange("min_range_m", 0.0, 100.0, c.min_range_m);
  c.max_range_m = r.inRange("max_range_m", 0.0, 100.0, c.max_range_m);
  if (c.max_range_m <= c.min_range_m) throw r.error("max_range_m", "must exceed min_range_m");
  c.depth_noise_std_at_1m_m = r.inRange("depth_noise_std_at_1m_m", 0.0, 1.0, c.depth_noise_std_at_1m_m);
  c.dropout_probability = r.inRange("dropout_probability", 0.0, 1.0, c.dropout_probability);
  c.batched_ray_cast = r.boolean("batched_ray_cast", c.batched_ray_cast);
  r.finish();
  return c;
}

}  // namespace detail

PinholeIntrinsics intrinsicsOf(const CameraSpec& spec) {
  PinholeIntrinsics k;
  k.width_px = spec.width_px;
  k.height_px = spec.height_px;
  k.focal_px = 0.5 * spec.width_px / std::tan(0.5 * spec.horizontal_fov_rad);
  k.cx_px = 0.5 * spec.width_px;
  k.cy_px = 0.5 * spec.height_px;
  return k;
}

Eigen::Isometry3d cameraPoseOf(const CameraSpec& spec) {
  const Eigen::Vector3d z = (spec.look_at_m - spec.position_m).normalized();
  const Eigen::Vector3d up = (spec.up_hint - spec.up_hint.dot(z) * z).normalized();
  const Eigen::Vector3d y = -up;  // image rows grow downwards
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear().col(0) = y.cross(z);
  pose.linear().col(1) = y;
  pose.linear().col(2) = z;
  pose.translation() = spec.position_m;
  return pose;
}

}  // namespace sim
