#include <iostream>
#include <memory>

#include "harness/commands.hpp"
#include "../src/result_dir.hpp"

namespace harness {

void addCompareCommand(CLI::App& app) {
  auto dirs = std::make_shared<std::vector<std::string>>();
  auto* cmd = app.add_subcommand("compare", "Compare result directories side by side, with 95% intervals");
  cmd->add_option("RESULT_DIR", *dirs, "Two or more result directories; the first is the reference")
      ->required()
      ->expected(2, -1);
  cmd->callback([dirs] {
    std::vector<common::Json> summaries;
    for (const auto& d : *dirs) summaries.push_back(readSummary(d));
    std::cout << compareMarkdown(*dirs, summaries);
  });
}

}  // namespace harness
