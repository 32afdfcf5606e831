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
/// Where the F/T sensor's frame is: {"body": a body name, "offset_m": the frame's origin in the body frame}
/// (its axes are the body's).
common::Json sensorFrameJson(const sim::World& world);

}  // namespace tasks
