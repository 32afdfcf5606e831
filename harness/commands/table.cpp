#include <memory>

#include "harness/commands.hpp"

namespace harness {

void addTableCommand(CLI::App& app) {
  struct Options {
    std::vector<std::string> dirs;
    bool paper = false;
  };
  auto opt = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("table", "Print the attempt-count table of result directories");
  cmd->add_option("RESULT_DIR", opt->dirs, "Result directories")->required();
  cmd->add_flag("--paper", opt->paper, "Add the paper's Table II column");
  cmd->callback([] { throw NotImplemented("table"); });
}

}  // namespace harness
