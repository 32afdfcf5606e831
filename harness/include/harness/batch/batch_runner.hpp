#pragma once
// `harness run` at scale: plan → (shard) → resume check → runs in child processes → summary from the logs.
//
//   RESULT_DIR/batch.json          the batch's inputs (manifest.hpp); written before any run starts
//   RESULT_DIR/runs/<id>.jsonl     one per run, written by the task (plus the task's other run files)
//   RESULT_DIR/runs/<id>.failed    the error of a run that failed or crashed (the batch goes on)
//   RESULT_DIR/summary.json        from the logs, in batch order (result_writer.hpp); no timings
//   RESULT_DIR/table.md
//   RESULT_DIR/timing.json         wall time per run and of the batch, steps/s (not deterministic)
//
// The task is known only through tasks::Task (tasks/task.hpp), found by the experiment's "task".
#include <cstdint>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "common/json_file.hpp"
#include "harness/batch/run_plan.hpp"
#include "harness/batch/shard.hpp"
#include "tasks/recording/record_selection.hpp"

namespace harness::batch {

struct BatchOptions {
  std::string experiment_path;
  std::vector<std::string> overrides;  ///< --set
  std::string out_dir;                 ///< empty: out/<experiment name>
  std::optional<std::vector<std::uint64_t>> seeds;  ///< --seeds A..B; none = the experiment's
  Shard shard;                         ///< --shard K/N; 1/1 = the whole batch
  int jobs = 1;                        ///< child processes at once
  bool resume = false;
  bool quiet = false;  ///< no progress line (it is also off when stderr is not a terminal)
  tasks::RecordSelection record;  ///< --record: trials to record (recording changes no result)
};

struct RunTiming {
  std::string run_id;
  double wall_time_s = 0;
};

struct BatchReport {
  const tasks::Task* task = nullptr;
  std::string out_dir;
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

/// Runs the batch. Validates every group of the batch (the task's parse: world, tree, skills, every file)
/// before it creates --out or writes anything. Throws common::InputError for bad input (including a run's
/// InputError, which stops the batch: every run would hit it), for an --out that holds another batch or files
/// of something else, and for an --out another process holds (DIR/.lock, common::DirLock, held throughout).
BatchReport runBatch(const BatchOptions& options, std::ostream& progress);

/// How `harness run` ends after a batch that wrote its results: exit 0 with no message when every run is done,
/// else 3 (some runs failed) or 4 (all did) and the one line it prints.
struct RunVerdict {
  int exit_code = 0;
  std::string message;
};
RunVerdict runVerdict(const BatchReport& report);

/// The closing lines: table, errors, runs, wall time, simulated time, steps/s.
std::string reportScreen(const BatchReport& report);

}  // namespace harness::batch
