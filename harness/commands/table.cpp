#include <iostream>
#include <memory>

#include "../src/result_dir.hpp"
#include "harness/commands.hpp"

namespace harness {

void writeTables(std::ostream& out, const std::vector<std::string>& dirs, bool paper) {
  for (std::size_t i = 0; i < dirs.size(); ++i) {
    const ResultSummary r = readResult(dirs[i]);
    if (dirs.size() > 1) out << (i ? "\n" : "") << "## " << dirs[i] << "\n\n";
    out << renderingSummary(dirs[i] + "/summary.json", [&] { return r.task->table(r.summary, paper); });
  }
}

void addTableCommand(CLI::App& app) {
  struct Options {
    std::vector<std::string> dirs;
    bool paper = false;
  };
  auto opt = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("table", "Print the result table of result directories");
  cmd->add_option("RESULT_DIR", opt->dirs, "Result directories")->required();
  cmd->add_flag("--paper", opt->paper, "Add the paper's reference column (peg-ring: Table II)");
  cmd->callback([opt] { writeTables(std::cout, opt->dirs, opt->paper); });
}

}  // namespace harness
