#include "harness/batch/result_writer.hpp"

#include <filesystem>
#include <sstream>

#include "common/atomic_file.hpp"
#include "harness/batch/run_status.hpp"
#include "tasks/peg_ring/summary.hpp"

namespace harness::batch {

namespace fs = std::filesystem;
using common::Json;

Json summarizeRuns(const std::string& result_dir, const BatchPlan& plan, const std::vector<PlannedRun>& runs) {
  std::vector<tasks::peg_ring::GroupRuns> groups;
  for (const auto& g : plan.groups) groups.push_back({g.name, g.assignments, {}});
  Json failed = Json::array();
  long long trial_errors = 0;
  for (const auto& run : runs) {
    const std::string failure = runFailurePath(result_dir, run);
    const bool run_failed = fs::exists(failure);
    if (run_failed) failed.push_back({{"run_id", run.run_id}, {"error", common::readTextFile(failure)}});
    const std::string log = runLogPath(result_dir, run);
    // A run that threw before its header has no log; one that threw later keeps its whole trials.
    if (run_failed && (!fs::exists(log) || common::readTextFile(log).find('\n') == std::string::npos)) continue;
    groups.at(run.group).runs.push_back(tasks::peg_ring::readRunLog(log));
    for (const auto& t : groups[run.group].runs.back().trials) trial_errors += t.error.empty() ? 0 : 1;
  }
  Json summary = tasks::peg_ring::summarize(plan.base, groups);
  summary["failed_runs"] = failed;
  summary["errors"] = {{"trials", trial_errors}, {"runs", failed.size()}};
  return summary;
}

Json writeResult(const std::string& result_dir, const BatchPlan& plan, const std::vector<PlannedRun>& runs) {
  const Json summary = summarizeRuns(result_dir, plan, runs);
  common::writeFileAtomic((fs::path(result_dir) / "summary.json").string(), summary.dump(2) + "\n");
  common::writeFileAtomic((fs::path(result_dir) / "table.md").string(), tasks::peg_ring::tableMarkdown(summary, false));
  return summary;
}

std::string resultScreen(const Json& summary) {
  std::ostringstream s;
  s << tasks::peg_ring::tableMarkdown(summary, false);
  const Json& e = summary.at("errors");
  s << "\nerrors: " << e.at("trials") << " trial(s), " << e.at("runs") << " failed run(s)\n";
  for (const auto& f : summary.at("failed_runs"))
    s << "  " << f.at("run_id").get<std::string>() << ": " << f.at("error").get<std::string>() << '\n';
  return s.str();
}

}  // namespace harness::batch
