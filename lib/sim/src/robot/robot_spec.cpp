#include "robot_spec.hpp"

#include <cstdlib>
#include <fstream>
#include <memory>

#include "common/path_probe.hpp"
#include "urdf_chain.hpp"

namespace sim::detail {
namespace {

RobotSpec parseObject(const common::JsonReader& r) {
  RobotSpec s;
  s.source = r.file();
  s.name = r.string("name", "robot");
  s.urdf = common::resolveRelativeTo(r.file(), r.string("urdf"));
  if (!std::ifstream(s.urdf)) throw r.error("urdf", "cannot open '" + s.urdf + "'");
  s.base_link = r.string("base_link", s.base_link);
  s.flange_link = r.string("flange_link", s.flange_link);
  s.flange_rpy_rad = r.vector("flange_rpy_rad", 3, s.flange_rpy_rad);
  if (s.flange_rpy_rad.cwiseAbs().maxCoeff() > 10) throw r.error("flange_rpy_rad", "each angle must lie within ±10 rad");
  if (r.has("packages")) {
    const common::Json& packages = r.raw("packages");
    if (!packages.is_object()) throw r.error("packages", "expected an object mapping package names to directories");
    for (const auto& [name, dir] : packages.items()) {
      if (!dir.is_string()) throw r.error("packages." + name, "expected a directory name (a string)");
      const std::string path = common::resolveRelativeTo(r.file(), dir.get<std::string>());
      if (!common::isDirectory(path)) throw r.error("packages." + name, "'" + path + "' is not a directory");
      s.packages[name] = path;
    }
  }
  s.base_position_m = r.vector("base_position_m", 3, s.base_position_m);
  s.base_yaw_rad = r.inRange("base_yaw_rad", -10.0, 10.0, s.base_yaw_rad);
  if (r.has("home_joint_positions_rad")) s.home_joint_positions_rad = r.numbers("home_joint_positions_rad");
  s.controller_rate_hz = r.inRange("controller_rate_hz", 1.0, 1e6, s.controller_rate_hz);
  s.latency_steps = static_cast<int>(r.integerInRange("latency_steps", 0, 1000, s.latency_steps));
  s.null_space_stiffness_nm_per_rad = r.nonNegative("null_space_stiffness_nm_per_rad", s.null_space_stiffness_nm_per_rad);
  s.null_space_damping_nm_s_per_rad = r.nonNegative("null_space_damping_nm_s_per_rad", s.null_space_damping_nm_s_per_rad);
  s.singularity_damping_m = r.inRange("singularity_damping_m", 0.0, 1.0, s.singularity_damping_m);
  s.material = r.string("material", s.material);
  s.inertia_shaping = r.boolean("inertia_shaping", s.inertia_shaping);
  s.transpose_below_torque_scale = r.inRange("transpose_below_torque_scale", 0.0, 1.0, s.transpose_below_torque_scale);
  r.finish();
  s.chain = std::make_shared<const UrdfChain>(loadUrdfChain(s.urdf, chainOptions(s)));
  return s;
}

}  // namespace

UrdfChainOptions chainOptions(const RobotSpec& robot) {
  UrdfChainOptions options;
  options.base_link = robot.base_link;
  options.flange_link = robot.flange_link;
  options.flange_rpy_rad = robot.flange_rpy_rad;
  options.packages.packages = robot.packages;
  const char* ros = std::getenv("ROS_PACKAGE_PATH");
  options.packages.ros_package_path = ros ? ros : "";
  return options;
}

RobotSpec parseRobotSpec(const common::Json& value, const std::string& world_source) {
  if (value.is_string()) {
    const std::string path = common::resolveRelativeTo(world_source, value.get<std::string>());
    const common::Json document = common::readJsonFile(path);
    if (!document.is_object()) throw common::InputError({path, 0, 0, ""}, "expected a JSON object");
    const common::JsonReader root(document, path);
    if (root.string("kind") != "robot")
      throw root.error("kind", "expected 'robot', found '" + root.string("kind") + "'");
    return parseObject(root);
  }
  if (!value.is_object())
    throw common::InputError({world_source, 0, 0, "robot"},
                             std::string("expected a robot file name or an object, found a ") + common::jsonTypeName(value));
  return parseObject(common::JsonReader(value, world_source, "robot"));
}

}  // namespace sim::detail
