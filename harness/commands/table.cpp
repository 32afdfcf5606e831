#include <iostream>
#include <memory>

#include "../src/result_dir.hpp"
#include "harness/commands.hpp"

namespace harness {

void addTableCommand(CLI::App& app) {
  struct Options {
    std::vector<std::string> dirs;
    bool paper = false;
  };
  auto opt = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("table", "Print the result table of result directories");
  cmd->add_option("RESULT_DIR", opt->dirs, "Result directories")->required();
  cmd->add_flag("--paper", opt->paper, "Add the paper's reference column (peg-ring: Table II)");
  cmd->callback([opt] {
    for (std::size_t i = 0; i < opt->dirs.size(); ++i) {
      const ResultSummary r = readResult(opt->dirs[i]);
      if (opt->dirs.size() > 1) std::cout << (i ? "\n" : "") << "## " << opt->dirs[i] << "\n\n";
      const std::string path = opt->dirs[i] + "/summary.json";
      std::cout << renderingSummary(path, [&] { return r.task->table(r.summary, opt->paper); });
    }
  });
}

}  // namespace harness
