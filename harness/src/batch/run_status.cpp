#include "harness/batch/run_status.hpp"

#include <filesystem>

#include "common/input_error.hpp"
#include "common/json_file.hpp"
#include "common/path_probe.hpp"

namespace harness::batch {

namespace fs = std::filesystem;

const char* runStateName(RunState state) {
  switch (state) {
    case RunState::Missing: return "missing";
    case RunState::Incomplete: return "incomplete";
    case RunState::Complete: return "complete";
    case RunState::Failed: return "failed";
  }
  return "?";
}

std::string runLogPath(const std::string& result_dir, const PlannedRun& run) {
  return (fs::path(result_dir) / "runs" / (run.run_id + ".jsonl")).string();
}

std::string runFailurePath(const std::string& result_dir, const PlannedRun& run) {
  return (fs::path(result_dir) / "runs" / (run.run_id + ".failed")).string();
}

std::vector<std::string> runFiles(const std::string& result_dir, const BatchPlan& plan, const PlannedRun& run) {
  std::vector<std::string> files;
  for (const auto& suffix : plan.task->runFileSuffixes())
    files.push_back((fs::path(result_dir) / "runs" / (run.run_id + suffix)).string());
  files.push_back(runFailurePath(result_dir, run));
  return files;
}

bool isResourceFailure(const std::string& error) {
  // What the machine said no to, not what the run did: fork/pipe failing, memory, file descriptors, disk,
  // or the kernel's OOM killer (SIGKILL of the run's child).
  for (const char* sign : {"fork: ", "pipe: ", "std::bad_alloc", "Cannot allocate memory", "Resource temporarily unavailable",
                           "Too many open files", "No space left on device", "no space left on device", "signal 9 ("})
    if (error.find(sign) != std::string::npos) return true;
  return false;
}

RunStatus inspectRun(const std::string& result_dir, const BatchPlan& plan, const PlannedRun& run) {
  RunStatus status;
  const std::string path = runLogPath(result_dir, run);
  const std::string failure = runFailurePath(result_dir, run);
  const bool failed = common::pathExists(failure);
  if (failed && isResourceFailure(common::readTextFile(failure))) {
    status.state = RunState::Incomplete;  // the machine's failure, not the run's: --resume redoes it
    return status;
  }
  if (!common::pathExists(path)) {
    status.state = failed ? RunState::Failed : RunState::Missing;
    return status;
  }
  status.log = plan.task->inspectLog(path);
  const tasks::LogStatus& log = status.log;
  if (!log.header) {
    status.state = failed ? RunState::Failed : RunState::Incomplete;
    return status;
  }
  if (log.run_id != run.run_id || log.seed != run.seed)
    throw common::InputError({path, 1, 0, "run_id"}, "log of run '" + log.run_id + "' (seed " +
                                                         std::to_string(log.seed) + "), expected '" + run.run_id + "'");
  if (failed) status.state = RunState::Failed;
  else if (!log.torn_tail && log.trials == run.trials) status.state = RunState::Complete;
  else if (log.trials > run.trials)
    throw common::InputError({path, 0, 0, ""}, "holds " + std::to_string(log.trials) + " trials, the experiment has " +
                                                   std::to_string(run.trials));
  else status.state = RunState::Incomplete;
  return status;
}

void discardRun(const std::string& result_dir, const BatchPlan& plan, const PlannedRun& run) {
  for (const auto& f : runFiles(result_dir, plan, run)) common::removeFileIfPresent(f);
}

}  // namespace harness::batch
