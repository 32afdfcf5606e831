#pragma once
// The static scene of a recording: each body's name, shape and size (what a viewer needs to draw it),
// and the table's pose (it never moves). Body names and order are sim::World::bodyNames().
#include "common/json_file.hpp"
#include "sim/world.hpp"

namespace tasks {

/// [{"name","shape":"box"|"cylinder"|"sphere"|"ring", size keys in metres}, ...] and the table's pose.
common::Json sceneJson(const sim::World& world);

}  // namespace tasks
