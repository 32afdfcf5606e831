#include "mesh_shape.hpp"

#include <LinearMath/btConvexHullComputer.h>
#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <cctype>
#include <sstream>

#include "common/input_error.hpp"
#include "common/json_file.hpp"
#include "common/path_probe.hpp"

namespace sim {
namespace {

[[noreturn]] void fail(const std::string& urdf_path, const std::string& message) {
  throw common::InputError({urdf_path, 0, 0, ""}, message);
}

// Bullet's hull of a point cloud (quickhull variant, exact for doubles); `shrink_m` moves every face
// inward by that much.
void computeHull(const HullVertices& points, double shrink_m, btConvexHullComputer& hull) {
  hull.compute(points.front().data(), static_cast<int>(sizeof(Eigen::Vector3d)), static_cast<int>(points.size()),
               shrink_m, 0);
}

// The computer works on coordinates rounded to a fixed-point grid (its output vertices are off by about
// 1e-6 of the extent, 2e-4 of a cylinder's volume): take each hull vertex from the input instead.
const Eigen::Vector3d& inputVertex(const btConvexHullComputer& hull, const HullVertices& points, int i) {
  return points[static_cast<std::size_t>(hull.original_vertex_index[i])];
}

HullVertices hullOf(const HullVertices& points) {
  btConvexHullComputer hull;
  computeHull(points, 0, hull);
  HullVertices out;
  out.reserve(static_cast<std::size_t>(hull.vertices.size()));
  for (int i = 0; i < hull.vertices.size(); ++i) out.push_back(inputVertex(hull, points, i));
  return out;
}

// `transform`: the node's frame in the file's (the product of its ancestors' transforms and its own).
void collect(const aiScene& scene, const aiNode& node, const aiMatrix4x4& transform, const Eigen::Vector3d& scale,
             std::vector<HullVertices>& pieces) {
  for (unsigned m = 0; m < node.mNumMeshes; ++m) {
    const aiMesh& mesh = *scene.mMeshes[node.mMeshes[m]];
    if (mesh.mNumFaces == 0 || mesh.mNumVertices == 0) continue;
    HullVertices points;
    points.reserve(mesh.mNumVertices);
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
      const aiVector3D p = transform * mesh.mVertices[v];
      points.emplace_back(scale.x() * p.x, scale.y() * p.y, scale.z() * p.z);
    }
    pieces.push_back(std::move(points));
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c)
    collect(scene, *node.mChildren[c], transform * node.mChildren[c]->mTransformation, scale, pieces);
}

std::string packageDirectory(const std::string& name, const std::string& uri, const std::string& urdf_path,
                             const PackagePaths& paths, const std::string& element) {
  if (const auto it = paths.packages.find(name); it != paths.packages.end()) return it->second;
  std::stringstream entries(paths.ros_package_path);
  std::string entry;
  while (std::getline(entries, entry, ':')) {
    if (entry.empty()) continue;
    while (entry.size() > 1 && entry.back() == '/') entry.pop_back();
    const std::string below = entry + "/" + name;
    if (common::isDirectory(below)) return below;
    const std::size_t slash = entry.find_last_of('/');
    if (entry.substr(slash == std::string::npos ? 0 : slash + 1) == name && common::isDirectory(entry)) return entry;
  }
  fail(urdf_path, element + ": unknown package '" + name + "' in '" + uri +
                      "' (name it in the robot file's \"packages\", or put a directory '" + name +
                      "' under a ROS_PACKAGE_PATH entry; ROS_PACKAGE_PATH='" + paths.ros_package_path + "')");
}

}  // namespace

std::string resolveMeshUri(const std::string& uri, const std::string& urdf_path, const PackagePaths& paths,
                           const std::string& element) {
  const std::string package_scheme = "package://", file_scheme = "file://";
  if (uri.rfind(package_scheme, 0) == 0) {
    const std::string rest = uri.substr(package_scheme.size());
    const std::size_t slash = rest.find('/');
    if (slash == std::string::npos || slash == 0 || slash + 1 == rest.size())
      fail(urdf_path, element + ": '" + uri + "' is not package://NAME/PATH");
    return packageDirectory(rest.substr(0, slash), uri, urdf_path, paths, element) + "/" + rest.substr(slash + 1);
  }
  if (uri.rfind(file_scheme, 0) == 0) return uri.substr(file_scheme.size());
  if (uri.find("://") != std::string::npos)
    fail(urdf_path, element + ": unsupported URI scheme in '" + uri + "' (package://, file:// or a path are)");
  if (uri.empty()) fail(urdf_path, element + ": empty filename");
  return common::resolveRelativeTo(urdf_path, uri);
}

std::vector<HullVertices> readMeshHulls(const std::string& mesh_path, const Eigen::Vector3d& scale,
                                        const std::string& urdf_path, const std::string& element) {
  if (!scale.allFinite() || (scale.array() == 0).any())
    fail(urdf_path, element + ": scale must be finite and non-zero on every axis");
  const common::PathProbe probe = common::probePath(mesh_path);
  if (probe.kind != common::PathKind::regular_file)
    fail(urdf_path, element + ": cannot open the mesh file '" + mesh_path + "'" +
                        (probe.reason.empty() ? std::string() : " (" + probe.reason + ")"));
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(mesh_path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices);
  if (!scene || !scene->mRootNode)
    fail(urdf_path, element + ": cannot read the mesh file '" + mesh_path + "': " + importer.GetErrorString());
  // Assimp puts a COLLADA file's <up_axis> (turned to Y up) and <unit> into the root node's transform.
  // RViz and MoveIt (geometric_shapes) drop that transform for .dae files, so a description's DAE meshes
  // are where its users see and collision-check them only if it is dropped here too.
  std::string extension = mesh_path.substr(std::min(mesh_path.size(), mesh_path.find_last_of('.') + 1));
  for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  const bool collada = extension == "dae" || extension == "zae";
  std::vector<HullVertices> pieces;
  collect(*scene, *scene->mRootNode, collada ? aiMatrix4x4() : scene->mRootNode->mTransformation, scale, pieces);
  if (pieces.empty()) fail(urdf_path, element + ": the mesh file '" + mesh_path + "' holds no triangle");
  std::vector<HullVertices> hulls;
  for (const HullVertices& points : pieces) {
    HullVertices hull = hullOf(points);
    Eigen::AlignedBox3d box;
    for (const auto& p : hull) box.extend(p);
    const double extent = box.sizes().maxCoeff();
    // A flat or degenerate piece (a single face, a line) has no inside: Bullet's hull of it is not solid.
    if (hull.size() < 4 || !(hullMassProperties(hull).volume_m3 > 1e-9 * extent * extent * extent))
      fail(urdf_path, element + ": the mesh file '" + mesh_path + "' is flat (its convex hull has no volume)");
    hulls.push_back(std::move(hull));
  }
  return hulls;
}

HullMassProperties hullMassProperties(const HullVertices& vertices) {
  HullMassProperties out;
  if (vertices.size() < 4) return out;
  btConvexHullComputer hull;
  computeHull(vertices, 0, hull);
  Eigen::Vector3d reference = Eigen::Vector3d::Zero();
  for (int i = 0; i < hull.vertices.size(); ++i) reference += inputVertex(hull, vertices, i);
  reference /= std::max(1, hull.vertices.size());
  const auto at = [&](int i) { return Eigen::Vector3d(inputVertex(hull, vertices, i) - reference); };
  // Tetrahedra from the reference point to each face's fan: V = det[a b c]/6, first moment V (a+b+c)/4,
  // second moment V/20 (aaᵀ + bbᵀ + ccᵀ + ssᵀ) with s = a+b+c (all relative to the reference point).
  double volume = 0;
  Eigen::Vector3d first = Eigen::Vector3d::Zero();
  Eigen::Matrix3d second = Eigen::Matrix3d::Zero();
  for (int f = 0; f < hull.faces.size(); ++f) {
    const btConvexHullComputer::Edge* start = &hull.edges[hull.faces[f]];
    const Eigen::Vector3d a = at(start->getSourceVertex());
    const btConvexHullComputer::Edge* e = start->getNextEdgeOfFace();
    for (; e->getNextEdgeOfFace() != start; e = e->getNextEdgeOfFace()) {
      const Eigen::Vector3d b = at(e->getSourceVertex()), c = at(e->getTargetVertex());
      const double v = a.dot(b.cross(c)) / 6.0;
      const Eigen::Vector3d s = a + b + c;
      volume += v;
      first += v * s / 4.0;
      second += v / 20.0 * (a * a.transpose() + b * b.transpose() + c * c.transpose() + s * s.transpose());
    }
  }
  if (volume < 0) {  // the faces' winding decides the sign, not the hull
    volume = -volume;
    first = -first;
    second = -second;
  }
  if (!(volume > 0)) return out;
  const Eigen::Vector3d g = first / volume;
  const Eigen::Matrix3d about_centroid = second - volume * g * g.transpose();
  out.volume_m3 = volume;
  out.centroid_m = reference + g;
  out.unit_density_inertia = about_centroid.trace() * Eigen::Matrix3d::Identity() - about_centroid;
  return out;
}

HullVertices decimateHull(const HullVertices& vertices, std::size_t max_count) {
  if (vertices.size() <= max_count) return vertices;
  HullVertices out;
  out.reserve(max_count);
  std::vector<double> distance(vertices.size(), 1e300);
  std::size_t next = 0;
  while (out.size() < max_count) {
    out.push_back(vertices[next]);
    std::size_t farthest = 0;
    for (std::size_t i = 0; i < vertices.size(); ++i) {
      distance[i] = std::min(distance[i], (vertices[i] - vertices[next]).squaredNorm());
      if (distance[i] > distance[farthest]) farthest = i;
    }
    next = farthest;
  }
  return out;
}

namespace detail {

btConvexHullShape* makeHullShape(const HullVertices& vertices, double margin_m, ShapeStore& shapes) {
  btConvexHullComputer hull;
  computeHull(vertices, margin_m, hull);
  auto* shape = shapes.make<btConvexHullShape>();
  for (int i = 0; i < hull.vertices.size(); ++i) shape->addPoint(hull.vertices[i], false);
  shape->setMargin(margin_m);
  shape->recalcLocalAabb();
  return shape;
}

}  // namespace detail
}  // namespace sim
