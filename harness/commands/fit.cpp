#include <memory>

#include "harness/commands.hpp"

namespace harness {

void addFitCommand(CLI::App& app) {
  struct Options {
    std::vector<std::string> demos;
    std::string out, variant = "modified", method = "ceres";
    int basis = 30;
  };
  auto opt = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("fit", "Fit a DMP skill to one or more demonstrations (CSV)");
  cmd->add_option("DEMO", opt->demos, "Demonstration CSV files (t,x,y,z)")->required();
  cmd->add_option("--out", opt->out, "Skill file to write (JSON)")->required();
  cmd->add_option("--variant", opt->variant, "DMP variant")
      ->check(CLI::IsMember({"classic", "rotation", "modified"}));
  cmd->add_option("--basis", opt->basis, "Basis functions per dimension");
  cmd->add_option("--method", opt->method, "Fitting method")
      ->check(CLI::IsMember({"lwr", "ceres", "ceres-trajectory"}));
  cmd->callback([] { throw NotImplemented("fit"); });
}

}  // namespace harness
