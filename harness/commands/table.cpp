#include <iostream>
#include <memory>

#include "harness/commands.hpp"
#include "../src/result_dir.hpp"
#include "tasks/peg_ring/summary.hpp"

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
  cmd->callback([opt] {
    for (std::size_t i = 0; i < opt->dirs.size(); ++i) {
      const auto summary = readSummary(opt->dirs[i]);
      if (opt->dirs.size() > 1) std::cout << (i ? "\n" : "") << "## " << opt->dirs[i] << "\n\n";
      std::cout << tasks::peg_ring::tableMarkdown(summary, opt->paper);
    }
  });
}

}  // namespace harness
