#include "harness/batch/result_writer.hpp"

#include <filesystem>
#include <sstream>

#include "common/atomic_file.hpp"
#include "common/path_probe.hpp"
#include "harness/batch/run_status.hpp"

namespace harness::batch {

namespace fs = std::filesystem;
using common::Json;

Json summarizeRuns(const std::string& result_dir, const BatchPlan& plan, const std::vector<PlannedRun>& runs) {
  std::vector<tasks::GroupLogs> groups;
  for (const auto& g : plan.groups) groups.push_back({g.name, g.assignments, {}});
  Json failed = Json::array();
  long long trial_errors = 0;
  for (const auto& run : runs) {
    const std::string failure = runFailurePath(result_dir, run);
    if (common::pathExists(failure)) failed.push_back({{"run_id", run.run_id}, {"error", common::readTextFile(failure)}});
    const std::string log = runLogPath(result_dir, run);
    // A run that failed before its header has no log; one that failed later keeps its whole trials.
    if (!common::pathExists(log)) continue;
    const tasks::LogStatus st = plan.task->inspectLog(log);
    if (!st.header) continue;
    groups.at(run.group).log_paths.push_back(log);
    trial_errors += st.trial_errors;
  }
  Json summary = plan.task->summarize(*plan.base, groups);
  summary["failed_runs"] = failed;
  summary["errors"] = {{"trials", trial_errors}, {"runs", failed.size()}};
  return summary;
}

Json writeResult(const std::string& result_dir, const BatchPlan& plan, const std::vector<PlannedRun>& runs) {
  const Json summary = summarizeRuns(result_dir, plan, runs);
  common::writeFileAtomic((fs::path(result_dir) / "summary.json").string(), summary.dump(2) + "\n");
  common::writeFileAtomic((fs::path(result_dir) / "table.md").string(), plan.task->table(summary, false));
  return summary;
}

std::string resultScreen(const tasks::Task& task, const Json& summary) {
  std::ostringstream s;
  s << task.table(summary, true);
  const Json& e = summary.at("errors");
  s << "\nerrors: " << e.at("trials") << " trial(s), " << e.at("runs") << " failed run(s)\n";
  for (const auto& f : summary.at("failed_runs"))
    s << "  " << f.at("run_id").get<std::string>() << ": " << f.at("error").get<std::string>() << '\n';
  return s.str();
}

}  // namespace harness::batch
