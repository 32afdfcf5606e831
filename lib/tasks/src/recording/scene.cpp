#include "tasks/recording/scene.hpp"

#include <Eigen/Geometry>

namespace tasks {
namespace {

common::Json vec(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

common::Json box(const std::string& name, const Eigen::Vector3d& size_m) {
  return {{"name", name}, {"shape", "box"}, {"size_m", vec(size_m)}};
}

}  // namespace

common::Json sceneJson(const sim::World& world) {
  const sim::WorldSpec& spec = world.spec();
  std::vector<Eigen::Isometry3d> poses;
  world.bodyPoses(poses);
  common::Json bodies = common::Json::array();
  for (const std::string& name : world.bodyNames()) {
    if (name == "table") {
      common::Json b = box(name, spec.table.size_m);
      const Eigen::Quaterniond q(poses[0].linear());
      b["pose"] = {poses[0].translation().x(), poses[0].translation().y(), poses[0].translation().z(),
                   q.x(), q.y(), q.z(), q.w()};
      bodies.push_back(b);
    } else if (name == "ring") {
      const sim::RingSpec& r = *spec.ring;
      // The pose is the hole's top-face centre; the ring hangs below it.
      bodies.push_back({{"name", name}, {"shape", "ring"}, {"inner_diameter_m", r.inner_diameter_m},
                        {"outer_diameter_m", r.outer_diameter_m}, {"height_m", r.height_m}});
    } else if (name == "flange") {
      bodies.push_back(box(name, spec.flange.size_m));
    } else if (name == "tool") {
      const sim::ToolSpec& t = spec.tool;
      if (t.type == sim::ToolType::peg)
        bodies.push_back({{"name", name}, {"shape", "cylinder"}, {"diameter_m", t.diameter_m}, {"length_m", t.length_m}});
      else if (t.type == sim::ToolType::sphere)
        bodies.push_back({{"name", name}, {"shape", "sphere"}, {"diameter_m", t.diameter_m}});
      else
        bodies.push_back(box(name, t.size_m));
    } else {
      bodies.push_back(box(name, spec.parts->size_m));
    }
  }
  return bodies;
}

}  // namespace tasks
