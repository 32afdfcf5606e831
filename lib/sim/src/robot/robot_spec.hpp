#pragma once
#include "common/json_file.hpp"
#include "sim/world_spec.hpp"
#include "urdf_chain.hpp"

namespace sim::detail {

/// The world's `robot` value: a string names a robot file (relative to `world_source`), an object
/// holds the keys inline. Relative `urdf` paths resolve against the file that states them.
RobotSpec parseRobotSpec(const common::Json& value, const std::string& world_source);

/// What loadUrdfChain needs from the robot's keys, with $ROS_PACKAGE_PATH read now.
UrdfChainOptions chainOptions(const RobotSpec& robot);

}  // namespace sim::detail
