#pragma once
// Collision meshes of robot descriptions: resolving a URDF's mesh URI to a file, reading the file (STL,
// OBJ, DAE and the other formats Assimp reads) into convex hulls, and a hull's volume and inertia. Bullet
// stays behind this header: a hull is its vertices.
#include <Eigen/Geometry>
#include <map>
#include <string>
#include <vector>

namespace sim {

/// A convex hull's vertices (m), in the frame of the mesh file after its scale.
using HullVertices = std::vector<Eigen::Vector3d>;

/// Where `package://NAME/...` URIs point: the robot file's "packages" map first (NAME -> directory),
/// then the ROS way, a directory NAME under one of the colon-separated `ros_package_path` entries (or an
/// entry that is itself named NAME).
struct PackagePaths {
  std::map<std::string, std::string> packages;
  std::string ros_package_path;  ///< normally $ROS_PACKAGE_PATH
};

/// The file a URDF `<mesh filename>` names: `package://NAME/REST`, `file:///ABS`, or a path relative to
/// the URDF file. Throws common::InputError naming `urdf_path` and `element` for an unknown package or
/// another URI scheme; the file's existence is checked by readMeshHulls.
std::string resolveMeshUri(const std::string& uri, const std::string& urdf_path, const PackagePaths& paths,
                           const std::string& element);

/// One convex hull per sub-mesh of the file (an OBJ object or group, a DAE geometry, an STL solid),
/// vertices multiplied by `scale` (per axis, the URDF's `scale`), node transforms of the file applied.
/// A concave link whose author split it into convex sub-meshes keeps its shape; one concave sub-mesh
/// becomes its hull. Throws common::InputError naming `urdf_path` and `element` (and the mesh file)
/// when the file is missing or unreadable, holds no triangle, is flat (a hull without volume), or the
/// scale is zero or not finite.
std::vector<HullVertices> readMeshHulls(const std::string& mesh_path, const Eigen::Vector3d& scale,
                                        const std::string& urdf_path, const std::string& element);

/// Volume, centroid and inertia of a solid convex hull of uniform density 1 kg/m³ (so the inertia,
/// about the centroid and along the hull's axes, is in kg·m² per kg/m³: multiply by the density).
struct HullMassProperties {
  double volume_m3 = 0;
  Eigen::Vector3d centroid_m = Eigen::Vector3d::Zero();
  Eigen::Matrix3d unit_density_inertia = Eigen::Matrix3d::Zero();
};
HullMassProperties hullMassProperties(const HullVertices& vertices);

/// At most `max_count` of the hull's vertices, spread over it (farthest-point order from the first):
/// the hull a viewer draws, a few kB however fine the collision mesh.
HullVertices decimateHull(const HullVertices& vertices, std::size_t max_count);

}  // namespace sim
