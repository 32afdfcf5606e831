#include <cstdio>
#include <iostream>
#include <memory>

#include "../src/batch_runner.hpp"
#include "../src/result_dir.hpp"
#include "harness/commands.hpp"
#include "tasks/peg_ring/summary.hpp"
#include "tasks/wiping/wiping_cli.hpp"

namespace harness {

void addRunCommand(CLI::App& app) {
  struct Options {
    std::string experiment, out_dir, seeds, shard;
    int jobs = 0;
    std::vector<std::string> sets;
    bool resume = false, quiet = false;
  };
  auto opt = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("run", "Run an experiment batch and write its result directory");
  cmd->add_option("EXPERIMENT", opt->experiment, "Experiment file (JSON)")->required();
  cmd->add_option("--out", opt->out_dir, "Result directory (default: out/<experiment name>)");
  cmd->add_option("--jobs", opt->jobs, "Parallel runs (default: one per hardware thread)")->check(CLI::PositiveNumber);
  cmd->add_option("--seeds", opt->seeds, "Seed range A..B (default: the experiment's seeds)");
  cmd->add_option("--set", opt->sets, "Override key.path=value (repeatable; world.* goes to the world file)");
  cmd->add_flag("--resume", opt->resume, "Continue an interrupted run in --out");
  cmd->add_option("--shard", opt->shard, "Run shard K/N of the runs");
  cmd->add_flag("--quiet", opt->quiet, "No progress on stderr");
  cmd->callback([opt] {
    if (opt->resume) throw NotImplemented("run --resume");
    if (!opt->shard.empty()) throw NotImplemented("run --shard");
    if (tasks::wiping::isWipingExperimentFile(opt->experiment))
      return tasks::wiping::runWipingCommand({opt->experiment, opt->out_dir, opt->seeds, opt->sets, opt->quiet});
    BatchOptions b;
    b.experiment = opt->experiment;
    b.out_dir = opt->out_dir;
    b.sets = opt->sets;
    b.seeds = opt->seeds;
    b.jobs = opt->jobs;
    b.quiet = opt->quiet;
    const BatchResult r = runBatch(b);
    std::cout << tasks::peg_ring::tableMarkdown(readSummary(r.out_dir), true) << '\n';
    std::printf("%d runs -> %s\nwall time %.1f s, simulated time %.1f s (real-time factor %.1f), %lld steps, %.0f steps/s\n",
                r.runs, r.out_dir.c_str(), r.wall_s, r.sim_time_s, r.sim_time_s / std::max(1e-9, r.wall_s), r.steps,
                static_cast<double>(r.steps) / std::max(1e-9, r.wall_s));
  });
}

}  // namespace harness
