// --set key.path=value on the shipped peg-ring world, then the world parser: each line of the input is one
// assignment, applied in order as the CLI applies its --set flags.
#include <sstream>

#include "common/json_file.hpp"
#include "fuzz_support.hpp"
#include "sim/world_spec.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const common::Json world = common::readJsonFile(SKILL_SOURCE_DIR "/worlds/peg_ring.json");
  fuzz::acceptsOrRejects([&] {
    common::Json doc = world;
    std::istringstream lines(fuzz::text(data, size));
    for (std::string line; std::getline(lines, line);) common::applyOverride(doc, line);
    (void)doc.dump();
    (void)sim::parseWorldSpec(doc, "fuzz.json");
  });
  return 0;
}
