#pragma once
// The static scene of a recording: each body's name, shape and size (what a viewer needs to draw it), and
// the pose of the bodies that never move. Body names and order are sim::World::bodyNames().
#include "common/json_file.hpp"
#include "sim/world.hpp"

namespace tasks {

/// [{"name", "shape": "box"|"cylinder"|"sphere"|"ring"|"compound", size keys in metres}, ...]; a compound
/// (an arm link) has "parts": [{"shape", size keys, "origin": pose in the link frame}]; the first
/// world.staticBodyCount() bodies have their "pose" (x y z qx qy qz qw), the others are posed frame by frame.
common::Json sceneJson(const sim::World& world);
/// An arm's chain (sim::ArmChain), from which a viewer poses the links from the frames' "joint_positions":
/// {"base": body, "base_pose": pose, "channel": "joint_positions", "joints": [{"name", "type": "revolute" |
/// "prismatic" | "fixed", "parent", "child" (body names), "origin": pose of the child frame in the parent frame
/// at q = 0, "axis": unit, child frame, "index": entry in the channel, -1 when fixed}]}; child = parent ·
/// origin · (rotation by q about axis | translation by q·axis).
common::Json armChainJson(const sim::World& world);
/// Robot worlds: header["chain"] = armChainJson(world). A free-flange header is left as it is.
void addArmChain(common::Json& header, const sim::World& world);
/// Where the F/T sensor's frame is: {"body": a body name, "offset_m": the frame's origin in the body frame}
/// (its axes are the body's).
common::Json sensorFrameJson(const sim::World& world);

}  // namespace tasks
