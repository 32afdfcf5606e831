#pragma once
// The static description of a depth camera (world file key `camera`; absent = no camera). Plain data.
//
// Pinhole model: the camera frame has x to the image's right, y down, z along the optical axis; a pixel
// (u, v) sees along (u + 0.5 − c_x) / f, (v + 0.5 − c_y) / f, 1) with f = (width / 2) / tan(fov / 2) and the
// principal point at the image centre. A depth pixel holds z (along the optical axis, m), 0 = no return.
#include <Eigen/Core>

namespace sim {

struct CameraSpec {
  int width_px = 160;
  int height_px = 120;  ///< in a file: 3/4 of width_px (rounded) unless given
  double horizontal_fov_rad = 0.9;  ///< the vertical one follows from square pixels
  /// The optical centre and a point on the optical axis (world frame); `up_hint` is the world direction
  /// that points up in the image (its part across the optical axis).
  Eigen::Vector3d position_m{0.55, 0.0, 0.8};
  Eigen::Vector3d look_at_m{0.55, 0.0, 0.0};
  Eigen::Vector3d up_hint{1.0, 0.0, 0.0};
  double rate_hz = 10.0;  ///< frames at t = 0, 1/rate, 2/rate, ... of simulated time
  double min_range_m = 0.1;   ///< nearer or farther surfaces give no return (depth 0)
  double max_range_m = 2.0;
  /// Gaussian depth noise σ(z) = σ₁ (z / 1 m)² (a stereo or structured-light camera's error grows with
  /// the square of the range at a fixed disparity error).
  double depth_noise_std_at_1m_m = 0.0015;
  double dropout_probability = 0.01;  ///< each pixel independently returns nothing (depth 0)
  /// true: each object is cast only against the pixels its bounding box covers, boxes by the slab test on
  /// the Bullet shape's extents; false: one btCollisionWorld::rayTest per pixel (the reference).
  bool batched_ray_cast = true;
};

}  // namespace sim
