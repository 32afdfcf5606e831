#pragma once
// Part detection from one depth image, with the camera's pose known (the robot's hand-eye calibration):
//
//   1. back-project every valid pixel to a world point p = T_camera · (z · ray(u, v));
//   2. fit the table plane n·p = d: start from the median height, then `plane_iterations` least-squares
//      refits (centroid + smallest principal axis) on the points within `plane_inlier_m` of the last plane;
//   3. mark the pixels whose height above the plane lies in [min_height_m, max_height_m] and whose point is
//      not on the robot (its pad and flange boxes, known from its own pose, grown by self_filter_margin_m);
//   4. connected components of the marked pixels (8-neighbourhood), at least `min_pixels` each;
//   5. per blob, on its top (points above 0.7 of its highest, not the sides a slanted ray also sees): the
//      area Σ (z / f)², the height (median), the centroid; a blob whose top area holds k ≥ 2 parts of the
//      known size (area ≥ (k − 0.3) parts) is split into k by k-means on those points (parts pushed together).
// A part's position is the centroid in the plane with z at half its height above the table.
#include <Eigen/Geometry>
#include <vector>

#include "sim/depth_image.hpp"

namespace tasks::wiping {

struct DetectionSpec {
  double plane_inlier_m = 0.004;
  int plane_iterations = 3;
  double min_height_m = 0.005;
  double max_height_m = 0.06;
  int min_pixels = 2;
  double self_filter_margin_m = 0.005;
  double part_size_m = 0.015;  ///< the known edge of a part (static layout), for splitting merged blobs
};

/// An oriented box of the robot (pad or flange) in the world: points inside it are the robot itself.
struct RobotBox {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  ///< box centre
  Eigen::Vector3d size_m = Eigen::Vector3d::Zero();
};

struct TablePlane {
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  ///< pointing up, towards the camera's side
  double offset_m = 0;                                ///< n·p = offset on the plane
  int inliers = 0;
  double rms_m = 0;
  double height_m(const Eigen::Vector3d& p) const { return normal.dot(p) - offset_m; }
};

struct DetectedPart {
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  double height_m = 0;  ///< top above the table plane
  double area_m2 = 0;   ///< visible top area of the blob (or its share after a split)
  int pixels = 0;
};

struct DetectionFrame {
  long long frame = -1;
  double stamp_s = 0;
  TablePlane plane;
  std::vector<DetectedPart> parts;
};

/// Whether p lies inside one of the robot's boxes grown by margin_m.
bool insideRobot(const std::vector<RobotBox>& robot, double margin_m, const Eigen::Vector3d& p);

/// Keeps its buffers between frames (no allocation once they have grown).
class PartDetector {
 public:
  explicit PartDetector(const DetectionSpec& spec) : spec_(spec) {}
  const DetectionFrame& detect(const sim::DepthImage& image, const std::vector<RobotBox>& robot);
  const DetectionFrame& last() const noexcept { return frame_; }
  const DetectionSpec& spec() const noexcept { return spec_; }
  /// Whether the last image shows bare table where a part centred at position_m would be: most of the 3×3
  /// pixels around the projection of its top return a point within min_height_m of the plane. False when
  /// something covers the spot (the pad, the arm, a pile), the pixels dropped out or the spot is out of view.
  bool showsTableAt(const Eigen::Vector3d& position_m) const;

 private:
  void fitPlane();
  void splitBlob(std::size_t first_point, std::size_t end_point, int count, const DetectedPart& whole);

  DetectionSpec spec_;
  DetectionFrame frame_;
  sim::PinholeIntrinsics intrinsics_;
  Eigen::Isometry3d camera_pose_ = Eigen::Isometry3d::Identity();
  std::vector<Eigen::Vector3d> points_;  ///< per pixel (valid where has_point_)
  std::vector<unsigned char> has_point_, marked_;
  std::vector<int> label_, stack_;
  std::vector<double> heights_, scratch_;
  std::vector<Eigen::Vector3d> blob_points_;
  std::vector<double> blob_heights_, blob_areas_;
};

}  // namespace tasks::wiping
