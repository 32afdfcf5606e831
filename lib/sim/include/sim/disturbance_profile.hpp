#pragma once
// Disturbance profiles (human pushes and drags on the flange) read from files of kind "disturbances":
//   {"kind": "disturbances", "events": [
//      {"type": "force", "start_s": 1.0, "duration_s": 0.3, "force_n": [0, 15, 0], "torque_nm": [0, 0, 0]},
//      {"type": "drag",  "start_s": 2.0, "duration_s": 0.5, "displacement_m": [0.05, 0, 0],
//       "stiffness_n_per_m": 20000}]}
#include <string>
#include <vector>

#include "common/json_file.hpp"
#include "sim/world.hpp"

namespace sim {

std::vector<Disturbance> parseDisturbanceProfile(const common::Json& document, const std::string& source);
std::vector<Disturbance> loadDisturbanceProfile(const std::string& path);

}  // namespace sim
