#include <memory>

#include "harness/commands.hpp"

namespace harness {

void addCompareCommand(CLI::App& app) {
  auto dirs = std::make_shared<std::vector<std::string>>();
  auto* cmd = app.add_subcommand("compare", "Compare result directories side by side with 95% intervals");
  cmd->add_option("RESULT_DIR", *dirs, "Two or more result directories")->required()->expected(2, -1);
  cmd->callback([] { throw NotImplemented("compare"); });
}

}  // namespace harness
