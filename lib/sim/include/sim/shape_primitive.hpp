#pragma once
// A collision primitive in the frame of the body it belongs to: what the URDF reader produces for an arm
// link, and what a viewer draws for it.
#include <Eigen/Geometry>
#include <vector>

namespace sim {

/// Cylinders and capsules lie along the primitive's z axis, centred on its origin. A convex piece is the
/// hull of its vertices (a URDF collision mesh gives one per sub-mesh, sim/mesh.hpp).
struct ShapePrimitive {
  enum class Kind { box, cylinder, sphere, capsule, convex };
  Kind kind = Kind::box;
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  ///< primitive frame in the body frame
  Eigen::Vector3d box_size_m = Eigen::Vector3d::Zero();
  double radius_m = 0;
  double length_m = 0;  ///< cylinder: full length; capsule: length of the cylindrical part
  std::vector<Eigen::Vector3d> hull_vertices_m;  ///< convex: the hull's vertices in the primitive frame
};

}  // namespace sim
