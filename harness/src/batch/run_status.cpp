#include "harness/batch/run_status.hpp"

#include <filesystem>

#include "common/input_error.hpp"
#include "tasks/peg_ring/record_json.hpp"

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

RunStatus inspectRun(const std::string& result_dir, const PlannedRun& run) {
  RunStatus status;
  const std::string path = runLogPath(result_dir, run);
  const bool failed = fs::exists(runFailurePath(result_dir, run));
  if (!fs::exists(path)) {
    status.state = failed ? RunState::Failed : RunState::Missing;
    return status;
  }
  // A log without one whole line has not got its header out yet: the kill came first.
  const std::string text = common::readTextFile(path);
  if (text.find('\n') == std::string::npos) {
    status.state = failed ? RunState::Failed : RunState::Incomplete;
    status.torn_tail = !text.empty();
    return status;
  }
  const tasks::peg_ring::RunLog log = tasks::peg_ring::readRunLog(path);
  if (log.header.run_id != run.run_id || log.header.seed != run.seed)
    throw common::InputError({path, 1, 0, "run_id"}, "log of run '" + log.header.run_id + "' (seed " +
                                                         std::to_string(log.header.seed) + "), expected '" +
                                                         run.run_id + "'");
  status.torn_tail = log.torn_tail;
  status.trials_logged = static_cast<int>(log.trials.size());
  for (std::size_t i = 0; i < log.trials.size(); ++i)
    if (log.trials[i].insertion != static_cast<int>(i))
      throw common::InputError({path, static_cast<int>(i) + 2, 0, "insertion"},
                               "trial records out of order: found insertion " +
                                   std::to_string(log.trials[i].insertion) + ", expected " + std::to_string(i));
  if (failed) status.state = RunState::Failed;
  else if (!log.torn_tail && status.trials_logged == run.trials) status.state = RunState::Complete;
  else if (status.trials_logged > run.trials)
    throw common::InputError({path, 0, 0, ""}, "holds " + std::to_string(status.trials_logged) +
                                                   " trials, the experiment has " + std::to_string(run.trials));
  else status.state = RunState::Incomplete;
  return status;
}

void discardRun(const std::string& result_dir, const PlannedRun& run) {
  fs::remove(runLogPath(result_dir, run));
  fs::remove(runFailurePath(result_dir, run));
}

}  // namespace harness::batch
