#include <memory>

#include "harness/commands.hpp"

namespace harness {

void addProbeCommand(CLI::App& app) {
  struct Options {
    std::string world, offset;
    std::vector<std::string> sets;
  };
  auto opt = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("probe", "One peg descent at an offset from the ring axis; prints a JSON line");
  cmd->add_option("WORLD", opt->world, "World file (JSON)")->required();
  cmd->add_option("--offset", opt->offset, "Offset dx,dy from the ring axis in metres")->required();
  cmd->add_option("--set", opt->sets, "Override key.path=value (repeatable)");
  cmd->callback([] { throw NotImplemented("probe"); });
}

}  // namespace harness
