#pragma once
// What --resume finds of a run in RESULT_DIR/runs/: nothing, a complete log, a failed run, or a log cut
// short by a kill (possibly with a torn last line).
//
// Resume works at run granularity: a complete (or failed) run is kept byte for byte, an incomplete one
// is deleted and redone from its start. Redoing trial k alone would need the task's state after trial
// k − 1 (for peg-ring the BLS weights after every incremental update, the RNG streams of the policy and the
// trial sampler), which the log does not carry; replaying the whole run rebuilds all of it exactly, and a run
// is short (tens of seconds), so at most one run per worker is lost to a kill.
#include <string>

#include "harness/batch/run_plan.hpp"

namespace harness::batch {

enum class RunState { Missing, Incomplete, Complete, Failed };
const char* runStateName(RunState state);

struct RunStatus {
  RunState state = RunState::Missing;
  tasks::LogStatus log;  ///< what the log holds (nothing when missing)
  bool done() const { return state == RunState::Complete || state == RunState::Failed; }
};

/// runs/<run-id>.jsonl
std::string runLogPath(const std::string& result_dir, const PlannedRun& run);
/// runs/<run-id>.failed: the error of a run that failed (the run's log holds the trials before it).
std::string runFailurePath(const std::string& result_dir, const PlannedRun& run);
/// Every file of the run: runs/<run-id><suffix> for the task's suffixes, and the failure file.
std::vector<std::string> runFiles(const std::string& result_dir, const BatchPlan& plan, const PlannedRun& run);

/// Whether a run's recorded error is the machine refusing a resource (fork, memory, file descriptors, disk
/// space, the OOM killer's SIGKILL) rather than the run failing: such a run is redone by --resume.
bool isResourceFailure(const std::string& error);

/// Complete = a header for this run and seed, then exactly run.trials whole trial records; Failed = a failure
/// file beside the log (unless isResourceFailure: then the run is Incomplete and redone). Throws common::InputError if the log belongs to another run or is damaged anywhere but
/// in its last line (a kill cannot do that; the file was edited).
RunStatus inspectRun(const std::string& result_dir, const BatchPlan& plan, const PlannedRun& run);

/// Removes what an incomplete run left, so that it can be redone from its start.
void discardRun(const std::string& result_dir, const BatchPlan& plan, const PlannedRun& run);

}  // namespace harness::batch
