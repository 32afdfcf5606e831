#pragma once
// One frame of the simulated depth camera and the pinhole geometry to read it (see camera_spec.hpp).
#include <Eigen/Geometry>
#include <vector>

#include "sim/camera_spec.hpp"

namespace sim {

struct PinholeIntrinsics {
  int width_px = 0, height_px = 0;
  double focal_px = 0;   ///< f_x = f_y (square pixels)
  double cx_px = 0, cy_px = 0;

  /// The camera-frame direction through the centre of pixel (u, v), scaled so that its z is 1: the point
  /// at depth z is z · ray(u, v).
  Eigen::Vector3d ray(int u, int v) const {
    return {(u + 0.5 - cx_px) / focal_px, (v + 0.5 - cy_px) / focal_px, 1.0};
  }
  /// Image coordinates (continuous; pixel u spans [u, u + 1)) of a camera-frame point with z > 0.
  Eigen::Vector2d project(const Eigen::Vector3d& p_camera) const {
    return {cx_px + focal_px * p_camera.x() / p_camera.z(), cy_px + focal_px * p_camera.y() / p_camera.z()};
  }
};

PinholeIntrinsics intrinsicsOf(const CameraSpec& spec);
/// The camera frame in the world (x right, y down, z optical axis) from position, look-at and up hint.
Eigen::Isometry3d cameraPoseOf(const CameraSpec& spec);

struct DepthImage {
  long long frame = -1;  ///< 0, 1, ...; −1 before the first frame
  double stamp_s = 0;    ///< simulated time the frame was taken
  PinholeIntrinsics intrinsics;
  Eigen::Isometry3d camera_pose = Eigen::Isometry3d::Identity();  ///< camera frame in the world
  std::vector<float> depth_m;  ///< row-major, width × height; z along the optical axis, 0 = no return

  float at(int u, int v) const { return depth_m[static_cast<std::size_t>(v) * intrinsics.width_px + u]; }
  /// The world point a valid pixel sees.
  Eigen::Vector3d pointAt(int u, int v) const { return camera_pose * (double(at(u, v)) * intrinsics.ray(u, v)); }
};

}  // namespace sim
