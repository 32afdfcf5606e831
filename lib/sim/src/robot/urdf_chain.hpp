#pragma once
// A URDF robot read into plain data: the serial chain from a base link to a flange link, every frame
// and inertia in Eigen types. Both the Bullet multibody and the KDL model are built from this one
// description, so the simulated arm and the controller's model cannot disagree about a parameter.
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "sim/mesh.hpp"
#include "sim/shape_primitive.hpp"

namespace sim::detail {

enum class JointType { fixed, revolute, continuous, prismatic };

/// One collision primitive of a link, in the link frame (`origin`).
using CollisionPrimitive = ShapePrimitive;

/// A link with the joint that connects it to the previous link of the chain (the base has none).
struct ChainLink {
  std::string name;
  std::string joint_name;
  JointType joint_type = JointType::fixed;
  Eigen::Isometry3d joint_origin = Eigen::Isometry3d::Identity();  ///< parent link frame -> this link frame at q = 0
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();                 ///< unit, this link's frame
  double lower = -1e30, upper = 1e30;   ///< rad or m; ±1e30 when unlimited (continuous)
  double max_velocity = 1e30;           ///< rad/s or m/s
  double max_effort = 1e30;             ///< N·m or N
  double damping = 0;                   ///< N·m·s/rad or N·s/m
  double friction = 0;                  ///< N·m or N (Coulomb)
  double mass_kg = 0;
  Eigen::Vector3d com_m = Eigen::Vector3d::Zero();          ///< in the link frame
  Eigen::Matrix3d inertia_kg_m2 = Eigen::Matrix3d::Zero();  ///< about the COM, link-frame axes
  std::vector<CollisionPrimitive> collisions;

  bool moving() const { return joint_type != JointType::fixed; }
};

struct UrdfChain {
  std::string source;  ///< the URDF file
  std::string robot_name;
  ChainLink base;                ///< joint fields unused
  std::vector<ChainLink> links;  ///< base's child first, flange link last
  int dof() const;
};

/// Which chain of a URDF to read, and where its meshes are.
struct UrdfChainOptions {
  std::string base_link;    ///< empty: the URDF's root
  std::string flange_link;  ///< empty: the end of the root's only branch
  /// The harness's flange frame (tool along −z) in the flange link's frame, as roll-pitch-yaw; the flange
  /// link is re-framed by it (a ROS `tool0` has z towards the tool: [π, 0, 0]).
  Eigen::Vector3d flange_rpy_rad = Eigen::Vector3d::Zero();
  PackagePaths packages;    ///< for package:// mesh URIs
};

/// Reads `path` with urdfdom and extracts the chain base_link -> flange_link. Collision meshes (STL, OBJ,
/// DAE...) become convex pieces, one per sub-mesh (sim/mesh.hpp); inertials are the URDF's as given.
/// Throws common::InputError naming the file and the element: unparsable XML or URDF (urdfdom's own
/// message), a mesh that cannot be found or read or has no volume, a floating or planar joint, a moving
/// link without <inertial>, a non-positive mass or an inertia that is not physical, a missing link, a
/// link off the chain that branches from it.
UrdfChain loadUrdfChain(const std::string& path, const UrdfChainOptions& options);
inline UrdfChain loadUrdfChain(const std::string& path, const std::string& base_link = "",
                               const std::string& flange_link = "") {
  UrdfChainOptions options;
  options.base_link = base_link;
  options.flange_link = flange_link;
  return loadUrdfChain(path, options);
}

}  // namespace sim::detail
