#pragma once
// `harness run` at scale: plan → (shard) → resume check → runs on a worker pool → summary from the logs.
//
//   RESULT_DIR/batch.json          the batch's inputs (manifest.hpp); written before any run starts
//   RESULT_DIR/runs/<id>.jsonl     one per run, appended and flushed per trial by the run function
//   RESULT_DIR/runs/<id>.failed    the error of a run that threw (the batch goes on)
//   RESULT_DIR/summary.json        from the logs, in batch order (result_writer.hpp); no timings
//   RESULT_DIR/table.md
//   RESULT_DIR/timing.json         wall time per run and of the batch, steps/s (not deterministic)
//
// The task itself is not known here: the caller passes a RunFunction that performs one run (one group,
// one seed) and appends its records to ctx.log_path. It is called from several threads at once, so it
// must keep all its state (world, policy, RNGs) local to the call.
#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

#include "common/json_file.hpp"
#include "harness/batch/run_plan.hpp"
#include "tasks/peg_ring/records.hpp"

namespace harness::batch {

struct BatchOptions {
  std::string experiment_path;
  std::vector<std::string> overrides;  ///< --set
  std::string out_dir;
  std::string seeds;  ///< --seeds A..B; empty = the file's
  std::string shard;  ///< --shard K/N; empty = the whole batch
  int jobs = 1;
  bool resume = false;
  bool quiet = false;  ///< no progress line (it is also off when stderr is not a terminal)
  /// Each run in its own child process (isolated_run.hpp): a crash fails that run only.
  bool isolate_runs = true;
};

/// What a run function gets: its group's spec, its seed and run id, where to log, and whom to tell.
struct RunContext {
  const RunGroup& group;
  const PlannedRun& run;
  std::string log_path;  ///< does not exist yet; create it, write the header, then one record per trial
  /// Call after each trial record is written (progress and error counts).
  std::function<void(const tasks::peg_ring::TrialRecord&)> trial_done;
};
using RunFunction = std::function<void(const RunContext&)>;

struct RunTiming {
  std::string run_id;
  double wall_time_s = 0;
};

struct BatchReport {
  std::size_t runs_total = 0;    ///< in this shard
  std::size_t runs_resumed = 0;  ///< kept from an earlier invocation
  std::size_t runs_executed = 0;
  std::size_t runs_failed = 0;   ///< of those executed now
  long long trials_executed = 0;
  long long steps_executed = 0;        ///< physics steps of the runs executed now
  double sim_time_executed_s = 0;
  double wall_time_s = 0;
  std::vector<RunTiming> timings;  ///< runs executed now, batch order
  common::Json summary;
};

/// Runs the batch. Throws common::InputError for bad input (including a run function's InputError, which
/// stops the batch: every run would hit it) and for an --out that holds another batch.
BatchReport runBatch(const BatchOptions& options, const RunFunction& run_one, std::ostream& progress);

/// The closing lines: table, errors, wall time, simulated time, steps/s.
std::string reportScreen(const BatchReport& report);

}  // namespace harness::batch
