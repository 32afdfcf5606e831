#include <cmath>
#include <iostream>
#include <memory>
#include <sstream>

#include "common/input_error.hpp"
#include "common/json_file.hpp"
#include "harness/commands.hpp"
#include "sim/probe.hpp"

namespace harness {
namespace {

Eigen::Vector2d parseOffset(const std::string& text) {
  std::istringstream in(text);
  double dx = 0, dy = 0;
  char comma = 0;
  if (!(in >> dx >> comma >> dy) || comma != ',' || !(in >> std::ws).eof() || !std::isfinite(dx) ||
      !std::isfinite(dy))
    throw common::InputError({"--offset", 0, 0, ""}, "expected 'dx,dy' in metres, found '" + text + "'");
  return {dx, dy};
}

common::Json wrenchJson(const sim::Wrench& w) {
  common::Json out = common::Json::array();
  for (int i = 0; i < 6; ++i) out.push_back(w[i]);
  return out;
}

}  // namespace

void addProbeCommand(CLI::App& app) {
  struct Options {
    std::string world, offset;
    std::vector<std::string> sets;
    std::uint64_t seed = 0;
  };
  auto opt = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("probe", "One peg descent at an offset from the ring axis; prints a JSON line");
  cmd->add_option("WORLD", opt->world, "World file (JSON)")->required();
  cmd->add_option("--offset", opt->offset, "Offset dx,dy from the ring axis in metres")->required();
  cmd->add_option("--set", opt->sets, "Override key.path=value (repeatable)");
  cmd->add_option("--seed", opt->seed, "Seed of the world's randomness (ring jitter, sensor noise)");
  cmd->callback([opt] {
    const Eigen::Vector2d offset = parseOffset(opt->offset);
    const sim::WorldSpec spec = sim::loadWorldSpec(opt->world, opt->sets);
    if (!spec.ring || spec.tool.type != sim::ToolType::peg)
      throw common::InputError({opt->world, 0, 0, "ring"}, "probe needs a world with a ring and a peg tool");
    common::Json out;
    try {
      const sim::ProbeResult r = sim::runProbe(spec, opt->seed, offset);
      out = {{"inserted", r.inserted},
             {"insertion_depth_m", r.insertion_depth_m},
             {"wrench", wrenchJson(r.wrench)},
             {"peak_wrench", wrenchJson(r.peak_wrench)},
             {"contact_time_s", r.contact_time_s},
             {"ring_shift_m", r.ring_shift_m},
             {"steps", r.steps},
             {"wall_s", r.wall_s},
             {"steps_per_second", r.steps_per_second}};
    } catch (const sim::PhysicsError& e) {
      out = {{"error", e.what()}};
      std::cout << out.dump() << std::endl;
      throw;  // a failed trial, not bad input: exit 1
    }
    out["offset_m"] = {offset.x(), offset.y()};
    out["contact_model"] = sim::toString(spec.contact.model);
    std::cout << out.dump() << std::endl;
  });
}

}  // namespace harness
