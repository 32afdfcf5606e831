#pragma once
// Helpers shared by the sim tests: the committed worlds, loaded with overrides.
#include <string>
#include <vector>

#include "sim/world_spec.hpp"

namespace sim_test {

inline std::string worldPath(const std::string& name) { return std::string(SKILL_SOURCE_DIR) + "/worlds/" + name; }

inline sim::WorldSpec pegRing(const std::vector<std::string>& overrides = {}) {
  return sim::loadWorldSpec(worldPath("peg_ring.json"), overrides);
}

}  // namespace sim_test
