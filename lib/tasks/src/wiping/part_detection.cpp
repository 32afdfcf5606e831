#include "tasks/wiping/part_detection.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>

namespace tasks::wiping {
namespace {

double median(std::vector<double>& values) {
  const auto mid = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), mid, values.end());
  return *mid;
}

// Points at least this share of a blob's highest point above the table are its top.
constexpr double kTopShare = 0.7;

}  // namespace

bool insideRobot(const std::vector<RobotBox>& robot, double margin_m, const Eigen::Vector3d& p) {
  for (const RobotBox& box : robot) {
    const Eigen::Vector3d local = box.pose.inverse() * p;
    if (((local.cwiseAbs() - 0.5 * box.size_m).array() <= margin_m).all()) return true;
  }
  return false;
}

bool PartDetector::showsTableAt(const Eigen::Vector3d& position_m) const {
  if (frame_.plane.inliers < 3) return false;
  const Eigen::Vector3d top = position_m + frame_.plane.normal * (0.5 * spec_.part_size_m);
  const Eigen::Vector3d in_camera = camera_pose_.inverse() * top;
  if (in_camera.z() <= 0) return false;
  const Eigen::Vector2d uv = intrinsics_.project(in_camera);
  const int u0 = static_cast<int>(std::floor(uv.x())), v0 = static_cast<int>(std::floor(uv.y()));
  int table = 0;
  for (int v = v0 - 1; v <= v0 + 1; ++v)
    for (int u = u0 - 1; u <= u0 + 1; ++u) {
      if (u < 0 || v < 0 || u >= intrinsics_.width_px || v >= intrinsics_.height_px) continue;
      const std::size_t i = static_cast<std::size_t>(v) * intrinsics_.width_px + u;
      if (has_point_[i] && std::abs(frame_.plane.height_m(points_[i])) < spec_.min_height_m) ++table;
    }
  return table >= 5;
}

const DetectionFrame& PartDetector::detect(const sim::DepthImage& image, const std::vector<RobotBox>& robot) {
  const sim::PinholeIntrinsics& k = image.intrinsics;
  const std::size_t n = image.depth_m.size();
  points_.resize(n);
  has_point_.assign(n, 0);
  marked_.assign(n, 0);
  label_.assign(n, -1);
  frame_.frame = image.frame;
  frame_.stamp_s = image.stamp_s;
  intrinsics_ = k;
  camera_pose_ = image.camera_pose;
  frame_.parts.clear();
  for (int v = 0; v < k.height_px; ++v)
    for (int u = 0; u < k.width_px; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * k.width_px + u;
      if (image.depth_m[i] <= 0) continue;
      points_[i] = image.pointAt(u, v);
      has_point_[i] = 1;
    }
  fitPlane();
  if (frame_.plane.inliers < 3) return frame_;
  if (frame_.plane.normal.dot(image.camera_pose.translation()) < frame_.plane.offset_m) {
    frame_.plane.normal = -frame_.plane.normal;  // heights grow towards the camera
    frame_.plane.offset_m = -frame_.plane.offset_m;
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (!has_point_[i]) continue;
    const double h = frame_.plane.height_m(points_[i]);
    marked_[i] = h >= spec_.min_height_m && h <= spec_.max_height_m &&
                 !insideRobot(robot, spec_.self_filter_margin_m, points_[i]);
  }

  const double part_area = spec_.part_size_m * spec_.part_size_m;
  for (std::size_t seed = 0; seed < n; ++seed) {
    if (!marked_[seed] || label_[seed] >= 0) continue;
    // Flood fill over the 8-neighbourhood.
    blob_points_.clear();
    blob_heights_.clear();
    blob_areas_.clear();
    stack_.assign(1, static_cast<int>(seed));
    label_[seed] = static_cast<int>(seed);
    while (!stack_.empty()) {
      const int i = stack_.back();
      stack_.pop_back();
      const double z = image.depth_m[static_cast<std::size_t>(i)];
      blob_areas_.push_back((z / k.focal_px) * (z / k.focal_px));
      blob_points_.push_back(points_[static_cast<std::size_t>(i)]);
      blob_heights_.push_back(frame_.plane.height_m(points_[static_cast<std::size_t>(i)]));
      const int u = i % k.width_px, v = i / k.width_px;
      for (int dv = -1; dv <= 1; ++dv)
        for (int du = -1; du <= 1; ++du) {
          const int uu = u + du, vv = v + dv;
          if (uu < 0 || vv < 0 || uu >= k.width_px || vv >= k.height_px) continue;
          const std::size_t j = static_cast<std::size_t>(vv) * k.width_px + uu;
          if (marked_[j] && label_[j] < 0) {
            label_[j] = static_cast<int>(seed);
            stack_.push_back(static_cast<int>(j));
          }
        }
    }
    if (static_cast<int>(blob_points_.size()) < spec_.min_pixels) continue;
    // The top face: the upper half of the blob's heights (slanted rays also see some of the sides).
    const double top = *std::max_element(blob_heights_.begin(), blob_heights_.end());
    std::size_t kept = 0;
    double area = 0;  // of the top only: the sides a slanted ray sees would count as more parts
    for (std::size_t j = 0; j < blob_points_.size(); ++j)
      if (blob_heights_[j] >= kTopShare * top) {
        area += blob_areas_[j];
        blob_points_[kept] = blob_points_[j];
        blob_heights_[kept] = blob_heights_[j];
        ++kept;
      }
    blob_points_.resize(kept);
    blob_heights_.resize(kept);
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    for (const auto& p : blob_points_) centroid += p;
    centroid /= static_cast<double>(kept);
    DetectedPart part;
    part.pixels = static_cast<int>(kept);
    part.area_m2 = area;
    scratch_.assign(blob_heights_.begin(), blob_heights_.end());
    part.height_m = median(scratch_);
    // Boundary pixels and the sides' upper band make a single part's top read up to ~1.4 areas.
    const int count = std::max(1, static_cast<int>(std::floor(area / part_area + 0.3)));
    if (count >= 2 && static_cast<int>(kept) >= 2 * count) {
      splitBlob(0, kept, count, part);
      continue;
    }
    const Eigen::Vector3d& nrm = frame_.plane.normal;
    part.position_m = centroid + nrm * (0.5 * part.height_m - frame_.plane.height_m(centroid));
    frame_.parts.push_back(part);
  }
  return frame_;
}

void PartDetector::fitPlane() {
  TablePlane& plane = frame_.plane;
  heights_.clear();
  for (std::size_t i = 0; i < points_.size(); ++i)
    if (has_point_[i]) heights_.push_back(points_[i].z());
  plane = TablePlane{};
  if (heights_.size() < 3) return;
  plane.offset_m = median(heights_);  // the table fills most of the view
  for (int it = 0; it < spec_.plane_iterations; ++it) {
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    Eigen::Matrix3d second = Eigen::Matrix3d::Zero();
    int count = 0;
    for (std::size_t i = 0; i < points_.size(); ++i) {
      if (!has_point_[i] || std::abs(plane.height_m(points_[i])) > spec_.plane_inlier_m) continue;
      mean += points_[i];
      second += points_[i] * points_[i].transpose();
      ++count;
    }
    if (count < 3) break;
    mean /= count;
    const Eigen::Matrix3d covariance = second / count - mean * mean.transpose();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(covariance);
    Eigen::Vector3d normal = eig.eigenvectors().col(0);
    if (normal.dot(plane.normal) < 0) normal = -normal;
    plane.normal = normal;
    plane.offset_m = normal.dot(mean);
    plane.inliers = count;
    plane.rms_m = std::sqrt(std::max(0.0, eig.eigenvalues()(0)));
  }
}

void PartDetector::splitBlob(std::size_t first_point, std::size_t end_point, int count, const DetectedPart& whole) {
  // k-means in the table plane, started from mutually farthest points (deterministic).
  const auto begin = blob_points_.begin() + static_cast<std::ptrdiff_t>(first_point);
  const auto end = blob_points_.begin() + static_cast<std::ptrdiff_t>(end_point);
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (auto it = begin; it != end; ++it) mean += *it;
  mean /= static_cast<double>(end - begin);
  std::vector<Eigen::Vector3d> centres{mean};
  while (static_cast<int>(centres.size()) <= count) {
    double farthest = -1;
    Eigen::Vector3d pick = mean;
    for (auto it = begin; it != end; ++it) {
      double d = std::numeric_limits<double>::infinity();
      for (const auto& c : centres) d = std::min(d, (*it - c).head<2>().squaredNorm());
      if (d > farthest) {
        farthest = d;
        pick = *it;
      }
    }
    centres.push_back(pick);
  }
  centres.erase(centres.begin());  // the blob's mean only seeded the first pick
  std::vector<Eigen::Vector3d> sums(centres.size());
  std::vector<int> members(centres.size());
  for (int iteration = 0; iteration < 10; ++iteration) {
    std::fill(sums.begin(), sums.end(), Eigen::Vector3d::Zero());
    std::fill(members.begin(), members.end(), 0);
    for (auto it = begin; it != end; ++it) {
      std::size_t best = 0;
      for (std::size_t c = 1; c < centres.size(); ++c)
        if ((*it - centres[c]).head<2>().squaredNorm() < (*it - centres[best]).head<2>().squaredNorm()) best = c;
      sums[best] += *it;
      ++members[best];
    }
    for (std::size_t c = 0; c < centres.size(); ++c)
      if (members[c] > 0) centres[c] = sums[c] / members[c];
  }
  const Eigen::Vector3d& nrm = frame_.plane.normal;
  for (std::size_t c = 0; c < centres.size(); ++c) {
    if (members[c] == 0) continue;
    DetectedPart part = whole;
    part.pixels = members[c];
    part.area_m2 = whole.area_m2 * members[c] / static_cast<double>(end - begin);
    part.position_m = centres[c] + nrm * (0.5 * whole.height_m - frame_.plane.height_m(centres[c]));
    frame_.parts.push_back(part);
  }
}

}  // namespace tasks::wiping
