#include "depth_camera.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>

#include "bullet_convert.hpp"

namespace sim::detail {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct PixelRect {
  int u0 = 0, v0 = 0, u1 = 0, v1 = 0;  ///< [u0, u1) × [v0, v1)
  bool empty() const { return u0 >= u1 || v0 >= v1; }
};

/// Entry depth of the ray o + t d into the box |x_i| ≤ h_i (local frame), or +inf; t ≥ 0.
double slabEntry(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Eigen::Vector3d& h) {
  double t_in = 0, t_out = kInf;
  for (int i = 0; i < 3; ++i) {
    if (std::abs(d[i]) < 1e-300) {
      if (std::abs(o[i]) > h[i]) return kInf;
      continue;
    }
    const double inv = 1.0 / d[i];
    double t0 = (-h[i] - o[i]) * inv, t1 = (h[i] - o[i]) * inv;
    if (t0 > t1) std::swap(t0, t1);
    t_in = std::max(t_in, t0);
    t_out = std::min(t_out, t1);
    if (t_in > t_out) return kInf;
  }
  return t_in;
}

}  // namespace

DepthCamera::DepthCamera(const CameraSpec& spec, std::uint64_t seed)
    : spec_(spec), period_s_(1.0 / spec.rate_hz), rng_(seed) {
  image_.intrinsics = intrinsicsOf(spec);
  image_.camera_pose = cameraPoseOf(spec);
  rotation_ = image_.camera_pose.linear();
  origin_ = image_.camera_pose.translation();
  const std::size_t n = static_cast<std::size_t>(spec.width_px) * spec.height_px;
  rays_.reserve(n);
  for (int v = 0; v < spec.height_px; ++v)
    for (int u = 0; u < spec.width_px; ++u) rays_.push_back(rotation_ * image_.intrinsics.ray(u, v));
  nearest_.assign(n, kInf);
  image_.depth_m.assign(n, 0.0f);
}

bool DepthCamera::offer(const btCollisionWorld& world, double time_s) {
  if (image_.frame >= 0 && time_s + 1e-9 < next_frame_s_) return false;
  const bool first = image_.frame < 0;
  take(world, time_s);
  next_frame_s_ = (first ? time_s : next_frame_s_) + period_s_;
  return true;
}

void DepthCamera::retake(const btCollisionWorld& world, double time_s) {
  if (image_.frame < 0) next_frame_s_ = time_s + period_s_;
  take(world, time_s);
}

void DepthCamera::take(const btCollisionWorld& world, double time_s) {
  const auto wall_start = std::chrono::steady_clock::now();
  castRays(world, image_.depth_m);
  // Every pixel draws its dropout and noise whatever it sees, so the stream never depends on the scene.
  for (std::size_t i = 0; i < image_.depth_m.size(); ++i) {
    const double drop = rng_.uniform();
    const double noise = rng_.normal();
    float& z = image_.depth_m[i];
    if (z <= 0) continue;
    const double sigma = spec_.depth_noise_std_at_1m_m * double(z) * double(z);
    z = drop < spec_.dropout_probability ? 0.0f : static_cast<float>(std::max(0.0, z + sigma * noise));
  }
  ++image_.frame;
  image_.stamp_s = time_s;
  render_wall_s_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
}

void DepthCamera::castRays(const btCollisionWorld& world, std::vector<float>& depth_m) {
  std::fill(nearest_.begin(), nearest_.end(), kInf);
  if (spec_.batched_ray_cast) {
    castBatched(world);
  } else {
    castPerRay(world);
  }
  depth_m.resize(nearest_.size());
  for (std::size_t i = 0; i < nearest_.size(); ++i) {
    const double z = nearest_[i];
    depth_m[i] = z >= spec_.min_range_m && z <= spec_.max_range_m ? static_cast<float>(z) : 0.0f;
  }
}

void DepthCamera::castPerRay(const btCollisionWorld& world) {
  for (std::size_t i = 0; i < rays_.size(); ++i) {
    const btVector3 from = toBt(origin_);
    const btVector3 to = toBt(Eigen::Vector3d(origin_ + spec_.max_range_m * 1.01 * rays_[i]));
    btCollisionWorld::ClosestRayResultCallback hit(from, to);
    world.rayTest(from, to, hit);
    if (hit.hasHit()) nearest_[i] = hit.m_closestHitFraction * spec_.max_range_m * 1.01;
  }
}

void DepthCamera::castBatched(const btCollisionWorld& world) {
  const btCollisionObjectArray& objects = world.getCollisionObjectArray();
  for (int i = 0; i < objects.size(); ++i) castObject(*objects[i]);
}

void DepthCamera::castObject(const btCollisionObject& object) {
  const btCollisionShape& shape = *object.getCollisionShape();
  const btTransform& pose = object.getWorldTransform();
  // The pixels the object's bounding box covers: all of them if a corner is behind the camera.
  btVector3 lo, hi;
  shape.getAabb(pose, lo, hi);
  const PinholeIntrinsics& k = image_.intrinsics;
  PixelRect rect{k.width_px, k.height_px, 0, 0};
  const Eigen::Matrix3d to_camera = rotation_.transpose();
  for (int c = 0; c < 8; ++c) {
    const Eigen::Vector3d corner((c & 1) ? hi.x() : lo.x(), (c & 2) ? hi.y() : lo.y(), (c & 4) ? hi.z() : lo.z());
    const Eigen::Vector3d p = to_camera * (corner - origin_);
    if (p.z() <= 1e-6) {
      rect = {0, 0, k.width_px, k.height_px};
      break;
    }
    const Eigen::Vector2d uv = k.project(p);
    rect.u0 = std::min(rect.u0, static_cast<int>(std::floor(uv.x())));
    rect.v0 = std::min(rect.v0, static_cast<int>(std::floor(uv.y())));
    rect.u1 = std::max(rect.u1, static_cast<int>(std::floor(uv.x())) + 1);
    rect.v1 = std::max(rect.v1, static_cast<int>(std::floor(uv.y())) + 1);
  }
  rect = {std::max(rect.u0, 0), std::max(rect.v0, 0), std::min(rect.u1, k.width_px), std::min(rect.v1, k.height_px)};
  if (rect.empty()) return;

  const double far = spec_.max_range_m * 1.01;
  if (shape.getShapeType() == BOX_SHAPE_PROXYTYPE) {
    // The slab test on the box's margin-inflated extents (its collision surface), in its own frame. It is
    // exact; Bullet's ray-versus-convex casts are iterative and, on the sides of a 15 mm part, read up to
    // 2.4 mm short on one pixel in a thousand (sub-simplex, the default) or on one in a hundred (GJK).
    const Eigen::Vector3d h = toEigen(static_cast<const btBoxShape&>(shape).getHalfExtentsWithMargin());
    const Eigen::Matrix3d to_local = toEigen(pose.getBasis()).transpose();
    const Eigen::Vector3d o = to_local * (origin_ - toEigen(pose.getOrigin()));
    for (int v = rect.v0; v < rect.v1; ++v)
      for (int u = rect.u0; u < rect.u1; ++u) {
        const std::size_t i = static_cast<std::size_t>(v) * k.width_px + u;
        const double t = slabEntry(o, to_local * rays_[i], h);
        if (t < nearest_[i] && t <= far) nearest_[i] = t;
      }
    return;
  }
  for (int v = rect.v0; v < rect.v1; ++v)
    for (int u = rect.u0; u < rect.u1; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * k.width_px + u;
      const double t_max = std::min(nearest_[i], far);
      const btVector3 from = toBt(origin_);
      const btVector3 to = toBt(Eigen::Vector3d(origin_ + t_max * rays_[i]));
      btCollisionWorld::ClosestRayResultCallback hit(from, to);
        btCollisionWorld::rayTestSingle(btTransform(btQuaternion::getIdentity(), from),
                                      btTransform(btQuaternion::getIdentity(), to),
                                      const_cast<btCollisionObject*>(&object), &shape, pose, hit);
      if (hit.hasHit()) nearest_[i] = std::min(nearest_[i], hit.m_closestHitFraction * t_max);
    }
}

}  // namespace sim::detail
