#include "tasks/peg_ring/task.hpp"

#include "tasks/peg_ring/nodes.hpp"
#include "tasks/peg_ring/record_json.hpp"
#include "tasks/peg_ring/report.hpp"
#include "tasks/peg_ring/run.hpp"
#include "tasks/peg_ring/spec.hpp"
#include "tasks/peg_ring/summary.hpp"
#include "tasks/recording/trial_files.hpp"

namespace tasks::peg_ring {
namespace {

const PegRingSpec& specOf(const TaskSpec& s) { return static_cast<const PegRingSpec&>(s); }

class PegRingTask final : public Task {
 public:
  std::string name() const override { return "peg_ring"; }
  std::string summaryKind() const override { return "result"; }

  std::shared_ptr<const TaskSpec> parse(const ExperimentSource& source) const override {
    return std::make_shared<PegRingSpec>(parsePegRingSpec(source));
  }
  void registerNodes(bt::Factory& factory) const override { registerPegRingNodes(factory, nullptr); }

  std::string defaultGroupName(const TaskSpec& spec) const override {
    return policyTypeName(specOf(spec).policy.type);
  }
  int trialsPerRun(const TaskSpec& spec) const override { return specOf(spec).totalInsertions(); }

  void run(const RunRequest& req) const override {
    RunLogWriter writer(req.log_path);
    RunRecording recording;
    recording.selection = req.record;
    recording.on_recording = [&](const TrialRecord& t, const std::string& rec, const std::string& btlog) {
      writeTrialFiles(req.log_path, req.run_id, t.insertion, rec, btlog);
    };
    runPegRing(specOf(req.spec), req.group, req.seed,
               {[&](const RunHeader& h) {
                  RunHeader header = h;  // the runner's id names the file; the header must say the same
                  header.run_id = req.run_id;
                  writer.write(header);
                },
                [&](const TrialRecord& t) {
                  writer.write(t);
                  req.trial_done(!t.error.empty());
                },
                req.record.off() ? nullptr : &recording});
  }

  LogStatus inspectLog(const std::string& path) const override {
    LogStatus st;
    const std::string text = common::readTextFile(path);
    if (text.find('\n') == std::string::npos) {  // the kill came before the header was out
      st.torn_tail = !text.empty();
      return st;
    }
    const RunLog log = readRunLog(path);
    st.header = true;
    st.run_id = log.header.run_id;
    st.seed = log.header.seed;
    st.torn_tail = log.torn_tail;
    st.trials = static_cast<int>(log.trials.size());
    st.steps = log.header.calibration_steps;
    st.sim_time_s = log.header.calibration_sim_time_s;
    for (std::size_t i = 0; i < log.trials.size(); ++i) {
      const TrialRecord& t = log.trials[i];
      if (t.insertion != static_cast<int>(i))
        throw common::InputError({path, static_cast<int>(i) + 2, 0, "insertion"},
                                 "trial records out of order: found insertion " + std::to_string(t.insertion) +
                                     ", expected " + std::to_string(i));
      st.trial_errors += t.error.empty() ? 0 : 1;
      st.steps += t.steps;
      st.sim_time_s += t.sim_time_s;
    }
    return st;
  }

  common::Json summarize(const TaskSpec& base, const std::vector<GroupLogs>& groups) const override {
    std::vector<GroupRuns> runs;
    for (const auto& g : groups) {
      runs.push_back({g.name, g.assignments, {}});
      for (const auto& p : g.log_paths) runs.back().runs.push_back(readRunLog(p));
    }
    return peg_ring::summarize(specOf(base), runs);
  }

  std::string table(const common::Json& summary, bool paper) const override { return tableMarkdown(summary, paper); }
  std::string compare(const std::vector<std::string>& dirs, const std::vector<common::Json>& summaries) const override {
    return compareMarkdown(dirs, summaries);
  }
  std::vector<std::string> plot(const std::string& dir, const common::Json& summary) const override {
    return plotResult(dir, summary);
  }
};

}  // namespace

std::shared_ptr<const Task> makeTask() { return std::make_shared<PegRingTask>(); }

}  // namespace tasks::peg_ring
