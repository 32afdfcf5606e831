#include <memory>

#include "harness/commands.hpp"

namespace harness {

void addTreeCommand(CLI::App& app) {
  struct Options {
    std::string tree, png, trace;
  };
  auto opt = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("tree", "Validate a behavior tree file; render it with graphviz");
  cmd->add_option("TREE", opt->tree, "BehaviorTree.CPP v4 XML file")->required();
  cmd->add_option("--png", opt->png, "Write a picture of the tree");
  cmd->add_option("--trace", opt->trace, "Tick trace (JSON Lines) to color the picture by");
  cmd->callback([] { throw NotImplemented("tree"); });
}

}  // namespace harness
