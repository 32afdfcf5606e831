#pragma once
// The simulated depth camera: ray casts against the Bullet collision world, then range limits, Gaussian
// depth noise growing with range and per-pixel dropout from its own seeded stream.
#include <btBulletCollisionCommon.h>

#include <cstdint>
#include <vector>

#include "common/random.hpp"
#include "sim/depth_image.hpp"

namespace sim::detail {

class DepthCamera {
 public:
  DepthCamera(const CameraSpec& spec, std::uint64_t seed);

  /// Takes a frame when one is due at `time_s` (the first at the first call). Returns true if it did.
  bool offer(const btCollisionWorld& world, double time_s);
  /// Takes a frame now whatever the schedule (after the scene was teleported); the schedule is kept.
  void retake(const btCollisionWorld& world, double time_s);
  const DepthImage& image() const { return image_; }
  double renderWall_s() const { return render_wall_s_; }

  /// The noise-free z-depth of every pixel (0 = nothing within range), cast as configured.
  void castRays(const btCollisionWorld& world, std::vector<float>& depth_m);

 private:
  void castBatched(const btCollisionWorld& world);
  void castPerRay(const btCollisionWorld& world);
  void castObject(const btCollisionObject& object);
  void take(const btCollisionWorld& world, double time_s);

  CameraSpec spec_;
  double period_s_;
  double next_frame_s_ = 0;
  Eigen::Matrix3d rotation_;               ///< camera to world
  Eigen::Vector3d origin_;
  std::vector<Eigen::Vector3d> rays_;      ///< per pixel, world frame, z-component 1 in the camera frame
  std::vector<double> nearest_;            ///< per pixel: nearest hit's depth so far (+inf: none)
  common::Random rng_;
  DepthImage image_;
  double render_wall_s_ = 0;
};

}  // namespace sim::detail
