#pragma once
// The seam between a task (peg-ring, wiping, ...) and the batch runner (harness/src/batch).
//
// The runner knows experiments only through this interface: it plans groups (sweep points) × seeds, hands
// each run to Task::run in a child process, checks logs for --resume through Task::inspectLog, and writes
// summary.json and table.md through Task::summarize and Task::table. `harness table`, `compare` and `plot`
// find the task of a result directory by its summary's "kind". A task is found by the experiment's "task"
// (findTask); adding one is described in lib/tasks/README.md ("Adding a task").
//
// Contract of a run, which makes resume, --jobs and --shard byte-identical to a plain serial batch:
// * its files are runs/<run_id><suffix> for the task's runFileSuffixes(), nothing else;
// * their bytes depend only on (spec, group name, run id, seed) — all state local to the call;
// * the log (suffix ".jsonl") is written so that a kill leaves a prefix of its final bytes (append and flush
//   per record, or write it whole and atomically, last); its first line names run_id and seed.
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "common/json_file.hpp"
#include "tasks/experiment_header.hpp"
#include "tasks/recording/record_selection.hpp"

namespace bt {
class Factory;
}

namespace tasks {

/// One group's validated experiment: the header every experiment has, parsed once (experiment_header.hpp);
/// a task derives its spec from this one with its own section (PegRingSpec, WipingSpec) and casts it back.
struct TaskSpec {
  virtual ~TaskSpec() = default;
  ExperimentHeader header;
};

/// One run as the runner hands it over.
struct RunRequest {
  const TaskSpec& spec;
  std::string group;     ///< the sweep point's name (defaultGroupName without a sweep)
  std::string run_id;    ///< names the run's files; the log's header must carry it
  std::uint64_t seed = 0;
  std::string log_path;  ///< runs/<run_id>.jsonl; does not exist yet
  /// Call after each trial record is written (progress and error counts).
  std::function<void(bool trial_error)> trial_done;
  /// `--record`: trials whose recordings go beside the log (runs/<run_id>.i<NNN>.rec and .btlog); tasks that
  /// cannot record ignore it.
  RecordSelection record;
};

/// What a run log says about its run, for --resume, merge and the closing figures.
struct LogStatus {
  bool header = false;     ///< a whole first line (else the run was killed before it began)
  std::string run_id;
  std::uint64_t seed = 0;
  int trials = 0;          ///< whole trial records, numbered 0, 1, … (the task checks the numbering)
  bool torn_tail = false;  ///< the last line was cut short (and is ignored)
  int trial_errors = 0;
  long long steps = 0;     ///< physics steps of the logged part of the run
  double sim_time_s = 0;
};

/// The logs of one group (in seed order) for a summary.
struct GroupLogs {
  std::string name;
  std::vector<std::string> assignments;
  std::vector<std::string> log_paths;  ///< runs that wrote at least their header
};

class Task {
 public:
  virtual ~Task() = default;
  /// The experiment's "task" value.
  virtual std::string name() const = 0;
  /// The summary.json "kind" this task writes (how `harness table` finds the task of a result).
  virtual std::string summaryKind() const = 0;

  /// Parses and validates one sweep point completely: the document, its world, tree, skills and every file it
  /// names, so that a batch whose every group parsed cannot fail on its input later. Throws common::InputError.
  /// What it loads stays in the spec for the runs (forked children share it): a run parses no file again.
  virtual std::shared_ptr<const TaskSpec> parse(const ExperimentSource& source) const = 0;
  /// Registers the task's behavior-tree leaves without a live context (built, never ticked): the same
  /// registration its run makes with the context, so a tree that builds here is one the run can build. parse
  /// checks the experiment's tree against these nodes and no other task's. None by default (no tree).
  virtual void registerNodes(bt::Factory& factory) const;
  /// The group name without a sweep (a column header of the table).
  virtual std::string defaultGroupName(const TaskSpec& spec) const = 0;
  /// Trial records a complete run writes.
  virtual int trialsPerRun(const TaskSpec& spec) const = 0;
  /// The suffixes of the run's files after runs/<run_id>: ".jsonl" (the log) first.
  virtual std::vector<std::string> runFileSuffixes() const { return {".jsonl"}; }

  /// Performs one run (see the contract above). Throws common::InputError for bad input, anything else for a
  /// failure of the run (recorded; the batch goes on).
  virtual void run(const RunRequest& request) const = 0;
  /// Reads a log (possibly cut short by a kill). Throws common::InputError if it is damaged anywhere but in
  /// its last line.
  virtual LogStatus inspectLog(const std::string& log_path) const = 0;

  /// summary.json from the logs alone (byte-identical for equal logs); the runner adds "failed_runs" and
  /// "errors".
  virtual common::Json summarize(const TaskSpec& base, const std::vector<GroupLogs>& groups) const = 0;
  /// The result table of a summary as Markdown (`paper`: with the paper's reference column, if the task has one).
  virtual std::string table(const common::Json& summary, bool paper) const = 0;
  /// Result directories side by side, the first as the reference.
  virtual std::string compare(const std::vector<std::string>& dirs, const std::vector<common::Json>& summaries) const = 0;
  /// Writes the plots of a result directory under DIR/plots and returns the PNG paths.
  virtual std::vector<std::string> plot(const std::string& result_dir, const common::Json& summary) const = 0;
};

/// The id of a run's files: the group's name made file-safe ([A-Za-z0-9._=-], others become '_'), then
/// "-seed<N>". A group name over 96 characters keeps a 96-character prefix and gets "~" and a 64-bit FNV-1a hash
/// of the full name, so file names stay short (a sweep over lists of disturbance events) and unique.
std::string runId(const std::string& group, std::uint64_t seed);

/// The task of an experiment's "task" value. Throws common::InputError naming `where` (file and key) and the
/// known tasks.
const Task& findTask(const std::string& name, const std::string& where = "");
/// The task whose summaryKind() is `kind`, or nullptr.
const Task* findTaskBySummaryKind(const std::string& kind);
/// Adds a task (tests add theirs); replaces one of the same name.
void registerTask(std::shared_ptr<const Task> task);
/// The names of the known tasks, sorted.
std::vector<std::string> taskNames();

}  // namespace tasks
