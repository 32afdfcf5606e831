#include <memory>

#include "harness/commands.hpp"

namespace harness {

void addRunCommand(CLI::App& app) {
  struct Options {
    std::string experiment, out_dir, seeds, shard;
    int jobs = 1;
    std::vector<std::string> sets;
    bool resume = false, quiet = false;
  };
  auto opt = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("run", "Run an experiment batch and write its result directory");
  cmd->add_option("EXPERIMENT", opt->experiment, "Experiment file (JSON)")->required();
  cmd->add_option("--out", opt->out_dir, "Result directory");
  cmd->add_option("--jobs", opt->jobs, "Parallel runs")->check(CLI::PositiveNumber);
  cmd->add_option("--seeds", opt->seeds, "Seed range A..B");
  cmd->add_option("--set", opt->sets, "Override key.path=value (repeatable)");
  cmd->add_flag("--resume", opt->resume, "Continue an interrupted run in --out");
  cmd->add_option("--shard", opt->shard, "Run shard K/N of the runs");
  cmd->add_flag("--quiet", opt->quiet, "No progress on stderr");
  cmd->callback([] { throw NotImplemented("run"); });
}

}  // namespace harness
