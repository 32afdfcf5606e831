#pragma once
// A collision primitive in the frame of the body it belongs to: what the URDF reader produces for an arm
// link, and what a viewer draws for it.
#include <Eigen/Geometry>

namespace sim {

/// Cylinders and capsules lie along the primitive's z axis, centred on its origin.
struct ShapePrimitive {
  enum class Kind { box, cylinder, sphere, capsule };
  Kind kind = Kind::box;
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  ///< primitive frame in the body frame
  Eigen::Vector3d box_size_m = Eigen::Vector3d::Zero();
  double radius_m = 0;
  double length_m = 0;  ///< cylinder: full length; capsule: length of the cylindrical part
};

}  // namespace sim
