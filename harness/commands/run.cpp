#include <iostream>
#include <memory>
#include <thread>

#include "harness/batch/batch_runner.hpp"
#include "harness/commands.hpp"

namespace harness {

void addRunCommand(CLI::App& app) {
  struct Options {
    std::string experiment, out_dir, seeds, shard, record = "none";
    int jobs = 0;
    std::vector<std::string> sets;
    bool resume = false, quiet = false;
  };
  auto opt = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("run", "Run an experiment batch and write its result directory");
  cmd->add_option("EXPERIMENT", opt->experiment, "Experiment file (JSON)")->required();
  cmd->add_option("--out", opt->out_dir, "Result directory (default: out/<experiment name>)")->check(nonEmptyPath());
  cmd->add_option("--jobs", opt->jobs, "Runs in parallel, each in a child process (default: one per hardware thread)")
      ->check(countInRange(1024));
  cmd->add_option("--seeds", opt->seeds, "Seed range A..B (default: the experiment's seeds)");
  cmd->add_option("--set", opt->sets, "Override key.path=value (repeatable; world.* goes to the world file)");
  cmd->add_flag("--resume", opt->resume, "Continue an interrupted run in --out");
  cmd->add_option("--shard", opt->shard, "Run shard K/N of the runs");
  cmd->add_flag("--quiet", opt->quiet, "No progress on stderr");
  cmd->add_option("--record", opt->record,
                  "Trials to record for `harness view`: none, all, failed, first:N, SEED:INSERTION[,...] (default none)");
  cmd->callback([opt] {
    batch::BatchOptions b;
    b.record = tasks::parseRecordSelection(opt->record);  // before anything is written
    b.experiment_path = opt->experiment;
    b.overrides = opt->sets;
    b.out_dir = opt->out_dir;
    if (!opt->seeds.empty()) b.seeds = tasks::parseSeedRange(opt->seeds);
    if (!opt->shard.empty()) b.shard = batch::parseShard(opt->shard);
    b.jobs = opt->jobs > 0 ? opt->jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    b.resume = opt->resume;
    b.quiet = opt->quiet;
    const batch::BatchReport report = batch::runBatch(b, std::cerr);
    std::cout << batch::reportScreen(report) << std::flush;
    const batch::RunVerdict verdict = batch::runVerdict(report);
    if (verdict.exit_code != 0) throw ExitStatus(verdict.exit_code, verdict.message);
  });
}

}  // namespace harness
