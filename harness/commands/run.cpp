#include <cstdio>
#include <iostream>
#include <memory>
#include <thread>

#include "harness/batch/batch_runner.hpp"
#include "harness/batch/peg_ring_run.hpp"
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
    if (tasks::wiping::isWipingExperimentFile(opt->experiment)) {
      if (opt->resume) throw NotImplemented("run --resume (wiping)");
      if (!opt->shard.empty()) throw NotImplemented("run --shard (wiping)");
      return tasks::wiping::runWipingCommand({opt->experiment, opt->out_dir, opt->seeds, opt->sets, opt->quiet});
    }
    // Peg-ring batches: harness/src/batch (plan, --jobs pool, --resume, --shard, progress, errors).
    batch::BatchOptions b{opt->experiment, opt->sets, opt->out_dir, opt->seeds, opt->shard,
                          opt->jobs > 0 ? opt->jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency())),
                          opt->resume, opt->quiet};
    const batch::BatchReport r = batch::runBatch(b, batch::pegRingRunFunction(), std::cerr);
    std::cout << tasks::peg_ring::tableMarkdown(r.summary, true) << '\n';
    std::printf("%zu runs (%zu now, %zu kept by --resume, %zu failed), %lld trial errors\n"
                "wall time %.1f s, simulated time %.1f s (real-time factor %.1f), %lld steps, %.0f steps/s\n",
                r.runs_total, r.runs_executed, r.runs_resumed, r.runs_failed,
                r.summary.at("errors").at("trials").get<long long>(), r.wall_time_s, r.sim_time_executed_s,
                r.sim_time_executed_s / std::max(1e-9, r.wall_time_s), r.steps_executed,
                static_cast<double>(r.steps_executed) / std::max(1e-9, r.wall_time_s));
  });
}

}  // namespace harness
