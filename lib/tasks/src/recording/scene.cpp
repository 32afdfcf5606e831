#include "tasks/recording/scene.hpp"

#include <Eigen/Geometry>
#include <cmath>

#include "sim/mesh.hpp"

namespace tasks {
namespace {

common::Json vec(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

common::Json pose(const Eigen::Isometry3d& p) {
  const Eigen::Quaterniond q(p.linear());
  return {p.translation().x(), p.translation().y(), p.translation().z(), q.x(), q.y(), q.z(), q.w()};
}

common::Json box(const std::string& name, const Eigen::Vector3d& size_m) {
  return {{"name", name}, {"shape", "box"}, {"size_m", vec(size_m)}};
}

common::Json primitive(const sim::ShapePrimitive& p) {
  common::Json j;
  switch (p.kind) {
    case sim::ShapePrimitive::Kind::box: j = {{"shape", "box"}, {"size_m", vec(p.box_size_m)}}; break;
    case sim::ShapePrimitive::Kind::cylinder:
      j = {{"shape", "cylinder"}, {"diameter_m", 2 * p.radius_m}, {"length_m", p.length_m}};
      break;
    case sim::ShapePrimitive::Kind::sphere: j = {{"shape", "sphere"}, {"diameter_m", 2 * p.radius_m}}; break;
    case sim::ShapePrimitive::Kind::capsule:
      j = {{"shape", "capsule"}, {"diameter_m", 2 * p.radius_m}, {"length_m", p.length_m}};
      break;
    case sim::ShapePrimitive::Kind::convex: {
      // The viewer draws the hull of these points: at most 48 of them, to 0.1 mm, however fine the
      // collision mesh, so a mesh arm adds a few kB to the header and nothing to the frames.
      common::Json v = common::Json::array();
      for (const Eigen::Vector3d& x : sim::decimateHull(p.hull_vertices_m, 48))
        for (int k = 0; k < 3; ++k) v.push_back(std::round(x[k] * 1e4) / 1e4);
      j = {{"shape", "hull"}, {"vertices_m", v}};
      break;
    }
  }
  j["origin"] = pose(p.origin);
  return j;
}

}  // namespace

common::Json sceneJson(const sim::World& world) {
  const sim::WorldSpec& spec = world.spec();
  std::vector<Eigen::Isometry3d> poses;
  world.bodyPoses(poses);
  const std::vector<std::string> names = world.bodyNames();
  common::Json bodies = common::Json::array();
  for (std::size_t i = 0; i < names.size(); ++i) {
    const std::string& name = names[i];
    common::Json b;
    if (name == "table") {
      b = box(name, spec.table.size_m);
    } else if (name.rfind("link:", 0) == 0) {
      common::Json parts = common::Json::array();
      for (const sim::ShapePrimitive& p : world.linkShapes(name)) parts.push_back(primitive(p));
      b = {{"name", name}, {"shape", "compound"}, {"parts", parts}};
    } else if (name == "ring") {
      const sim::RingSpec& r = *spec.ring;
      // The pose is the hole's top-face centre; the ring hangs below it.
      b = {{"name", name}, {"shape", "ring"}, {"inner_diameter_m", r.inner_diameter_m},
           {"outer_diameter_m", r.outer_diameter_m}, {"height_m", r.height_m}};
    } else if (name == "flange") {
      b = box(name, spec.flange.size_m);
    } else if (name == "tool") {
      const sim::ToolSpec& t = spec.tool;
      if (t.type == sim::ToolShape::cylinder)
        b = {{"name", name}, {"shape", "cylinder"}, {"diameter_m", t.diameter_m}, {"length_m", t.length_m}};
      else if (t.type == sim::ToolShape::sphere)
        b = {{"name", name}, {"shape", "sphere"}, {"diameter_m", t.diameter_m}};
      else
        b = box(name, t.size_m);
    } else {
      b = box(name, spec.parts->size_m);
    }
    if (i < world.staticBodyCount()) b["pose"] = pose(poses[i]);
    bodies.push_back(b);
  }
  return bodies;
}

common::Json armChainJson(const sim::World& world) {
  const sim::ArmChain chain = world.armChain();
  common::Json joints = common::Json::array();
  for (const sim::ArmJoint& j : chain.joints) {
    const char* type = j.type == sim::ArmJoint::Type::revolute    ? "revolute"
                       : j.type == sim::ArmJoint::Type::prismatic ? "prismatic"
                                                                   : "fixed";
    joints.push_back({{"name", j.name}, {"type", type}, {"parent", j.parent}, {"child", j.child},
                      {"origin", pose(j.origin)}, {"axis", vec(j.axis)}, {"index", j.index}});
  }
  return {{"base", chain.base},
          {"base_pose", pose(chain.base_pose)},
          {"channel", "joint_positions"},
          {"joints", joints}};
}

void addArmChain(common::Json& header, const sim::World& world) {
  if (world.spec().robot) header["chain"] = armChainJson(world);
}

common::Json sensorFrameJson(const sim::World& world) {
  const std::vector<std::string> names = world.bodyNames();
  // Free flange: the mount face, half the flange body's height below its centre. Arm: the flange link's
  // frame, the last link of the chain.
  if (world.spec().robot) return {{"body", names.back()}, {"offset_m", {0.0, 0.0, 0.0}}};
  return {{"body", "flange"}, {"offset_m", {0.0, 0.0, -0.5 * world.spec().flange.size_m.z()}}};
}

}  // namespace tasks
