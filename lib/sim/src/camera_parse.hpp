#pragma once
// Parsing the world file's `camera` section (called by parseWorldSpec).
#include "common/json_file.hpp"
#include "sim/camera_spec.hpp"

namespace sim::detail {

CameraSpec parseCameraSpec(const common::JsonReader& r);

}  // namespace sim::detail
