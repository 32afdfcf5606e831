#pragma once
// CONTRACT DRAFT (foundation): the static description of a world, parsed from worlds/*.json.
// The sim implementation fills in the fields; tasks use only what is named here and what sim adds.
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "common/json_file.hpp"

namespace sim {

struct WorldSpec;  // defined by lib/sim

/// Reads and validates a world file; `overrides` are --set assignments relative to the world's root
/// ("contact.model=hunt_crossley"). Throws common::InputError naming the file and key.
WorldSpec loadWorldSpec(const std::string& path, const std::vector<std::string>& overrides = {});
/// The same from an already parsed document; `source` names it in errors.
WorldSpec parseWorldSpec(const common::Json& document, const std::string& source);

}  // namespace sim
