#include "tasks/wiping/task.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <sstream>

#include "tasks/recording/trial_files.hpp"
#include "tasks/wiping/nodes.hpp"
#include "tasks/wiping/run.hpp"
#include "tasks/wiping/spec.hpp"
#include "tasks/wiping/wiping_table.hpp"

namespace tasks::wiping {
namespace {

namespace fs = std::filesystem;
using common::Json;

const WipingSpec& specOf(const TaskSpec& s) { return static_cast<const WipingSpec&>(s); }

// A run log: the header record, the result record (null until written), whether the last line was torn.
struct Log {
  Json header;
  Json result;
  bool torn_tail = false;
};

Log readLog(const std::string& path) {
  const std::string text = common::readTextFile(path);
  Log log;
  std::size_t begin = 0;
  int line = 0;
  while (begin < text.size()) {
    const std::size_t end = text.find('\n', begin);
    ++line;
    if (end == std::string::npos) {  // a kill mid-write (the log is written whole, so only by an edit)
      log.torn_tail = true;
      break;
    }
    const Json j = common::parseJsonText(text.substr(begin, end - begin), path + ":" + std::to_string(line));
    const std::string record = j.is_object() ? j.value("record", std::string()) : std::string();
    if (line == 1 && record != "header")
      throw common::InputError({path, 1, 0, "record"}, "expected the header record of a wiping run");
    if (line == 1) log.header = j;
    if (record == "result") log.result = j.at("result");
    begin = end + 1;
  }
  return log;
}

std::string fmt(double v, int precision) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(precision) << v;
  return s.str();
}

// Detection counts summed over the runs (`key`: every frame, or the initial layout); the median error is the
// median of the runs' medians.
Json pooledDetection(const Json& runs, const char* key) {
  long long frames = 0, visible = 0, matched = 0, missed = 0, false_blobs = 0;
  std::vector<double> medians;
  for (const auto& r : runs) {
    if (!r.contains(key) || r.at(key).at("frames").get<long long>() == 0) continue;
    const Json& d = r.at(key);
    frames += d.at("frames").get<long long>();
    visible += d.at("visible").get<long long>();
    matched += d.at("matched").get<long long>();
    missed += d.at("missed").get<long long>();
    false_blobs += d.at("false_blobs").get<long long>();
    medians.push_back(d.at("median_error_m").get<double>());
  }
  std::sort(medians.begin(), medians.end());
  return {{"frames", frames},
          {"visible", visible},
          {"matched", matched},
          {"missed", missed},
          {"false_blobs", false_blobs},
          {"recall", visible > 0 ? static_cast<double>(matched) / static_cast<double>(visible) : 1.0},
          {"false_blobs_per_frame", frames > 0 ? static_cast<double>(false_blobs) / static_cast<double>(frames) : 0.0},
          {"median_error_m", medians.empty() ? 0.0 : medians[medians.size() / 2]}};
}

Json groupSummary(const GroupLogs& g) {
  bool success = !g.log_paths.empty();
  double fraction = 0, strokes = 0, s1 = 0, s2 = 0, s3 = 0, sq = 0, fmax = 0, dmax = 0, force_set = 0;
  long long samples = 0;
  int recoveries = 0;
  Json times = Json::array(), runs = Json::array(), seeds = Json::array();
  for (const auto& path : g.log_paths) {
    const Log log = readLog(path);
    seeds.push_back(log.header.at("seed"));
    force_set = log.header.at("force_set_n").get<double>();
    if (log.result.is_null()) {
      success = false;
      continue;
    }
    const Json& r = log.result;
    success = success && r.at("success").get<bool>();
    fraction += r.at("parts_in_zone_fraction").get<double>();
    strokes += r.at("strokes").get<double>();
    s1 += r.at("skill_executions").at("skill1_transfer").get<double>();
    s2 += r.at("skill_executions").at("skill2_retreat").get<double>();
    s3 += r.at("skill_executions").at("skill3_stroke").get<double>();
    sq += r.at("force_sq_error_sum").get<double>();
    samples += r.at("force_samples").get<long long>();
    fmax = std::max(fmax, r.at("force_max_n").get<double>());
    dmax = std::max(dmax, r.at("max_deviation_m").get<double>());
    recoveries += r.at("recoveries").get<int>();
    for (const auto& t : r.at("recovery_times_s")) times.push_back(t);
    runs.push_back(r);
  }
  const double n = runs.empty() ? 1.0 : static_cast<double>(runs.size());
  return {{"name", g.name},
          {"assignments", g.assignments},
          {"seeds", seeds},
          {"runs_count", runs.size()},
          {"success", success},
          {"parts_in_zone_fraction", fraction / n},
          {"strokes", strokes / n},
          {"skill_executions", {{"skill1_transfer", s1 / n}, {"skill2_retreat", s2 / n}, {"skill3_stroke", s3 / n}}},
          {"force_set_n", force_set},
          {"force_rms_error_n", samples > 0 ? std::sqrt(sq / static_cast<double>(samples)) : 0.0},
          {"force_max_n", fmax},
          {"max_deviation_m", dmax},
          {"recoveries", recoveries},
          {"recovery_times_s", times},
          {"detection", pooledDetection(runs, "detection")},
          {"layout_detection", pooledDetection(runs, "layout_detection")},
          {"intervals", seedIntervalsJson(std::vector<Json>(runs.begin(), runs.end()))},
          {"runs", runs}};
}

// One column per (label, group): the rows of the paper's §III.A comparison.
std::string columnsTable(const std::vector<std::pair<std::string, const Json*>>& cols) {
  std::ostringstream out;
  out << "|";
  for (const auto& c : cols) out << " | " << c.first;
  out << " |\n|---|";
  for (std::size_t i = 0; i < cols.size(); ++i) out << "---|";
  out << '\n';
  const auto row = [&](const std::string& label, const std::function<std::string(const Json&)>& cell) {
    out << "| " << label << " |";
    for (const auto& c : cols) out << ' ' << cell(*c.second) << " |";
    out << '\n';
  };
  const auto num = [](const char* key, int precision) {
    return [key, precision](const Json& g) { return fmt(g.at(key).get<double>(), precision); };
  };
  row("runs", [](const Json& g) { return g.at("runs_count").dump(); });
  row("table clean (every run)", [](const Json& g) { return std::string(g.at("success").get<bool>() ? "yes" : "no"); });
  row("parts in the end zone", num("parts_in_zone_fraction", 3));
  row("strokes (mean)", num("strokes", 2));
  row("skill executions 1 / 2 / 3 (mean)", [](const Json& g) {
    const Json& s = g.at("skill_executions");
    return fmt(s.at("skill1_transfer").get<double>(), 1) + " / " + fmt(s.at("skill2_retreat").get<double>(), 1) +
           " / " + fmt(s.at("skill3_stroke").get<double>(), 1);
  });
  row("force RMS error (N)", [](const Json& g) {
    return fmt(g.at("force_rms_error_n").get<double>(), 3) + " (set " + fmt(g.at("force_set_n").get<double>(), 1) + ")";
  });
  row("force max (N)", num("force_max_n", 1));
  row("max deviation (m)", num("max_deviation_m", 3));
  row("recoveries", [](const Json& g) {
    std::string s = g.at("recoveries").dump();
    std::string times;
    for (const auto& t : g.at("recovery_times_s")) {
      const double v = t.get<double>();  // negative: the run ended before the pad was back on its track
      times += (times.empty() ? "" : ", ") + (v < 0 ? std::string("not resumed") : fmt(v, 2) + " s");
    }
    return times.empty() ? s : s + ": " + times;
  });
  const auto interval = [](const char* key, double scale, int precision) {
    return [key, scale, precision](const Json& g) {
      const Json& i = g.at("intervals").at(key);
      if (i.at("mean").is_null()) return std::string("–");
      std::string s = fmt(scale * i.at("mean").get<double>(), precision);
      if (!i.at("lo").is_null())
        s += " ± " + fmt(0.5 * scale * (i.at("hi").get<double>() - i.at("lo").get<double>()), precision);
      return s;
    };
  };
  row("strokes (mean ± 95 % over seeds)", interval("strokes", 1, 2));
  row("skill 1 / 2 / 3 executions (± 95 %)", [&](const Json& g) {
    return interval("skill1_transfer", 1, 1)(g) + " / " + interval("skill2_retreat", 1, 1)(g) + " / " +
           interval("skill3_stroke", 1, 1)(g);
  });
  row("paper's reading: skills 1+2 / skill 3 (strokes)", [&](const Json& g) {
    return interval("paper_reading_skill12", 1, 1)(g) + " / " + interval("paper_reading_skill3", 1, 1)(g);
  });
  row("force RMS error per run (N, ± 95 %)", interval("force_rms_error_n", 1, 3));
  row("recoveries per run (± 95 %)", interval("recoveries", 1, 2));
  row("recovery time (s, ± 95 %, per recovery)", interval("recovery_time_s", 1, 2));
  row("detection recall: initial layout / every frame", [](const Json& g) {
    if (g.at("detection").at("frames").get<long long>() == 0) return std::string("– (oracle)");
    return fmt(g.at("layout_detection").at("recall").get<double>(), 4) + " / " +
           fmt(g.at("detection").at("recall").get<double>(), 4);
  });
  row("detection median error (mm): layout / every frame", [](const Json& g) {
    if (g.at("detection").at("frames").get<long long>() == 0) return std::string("–");
    return fmt(1e3 * g.at("layout_detection").at("median_error_m").get<double>(), 2) + " / " +
           fmt(1e3 * g.at("detection").at("median_error_m").get<double>(), 2);
  });
  row("false blobs per frame", [](const Json& g) { return fmt(g.at("detection").at("false_blobs_per_frame").get<double>(), 3); });
  return out.str();
}

class WipingTask final : public Task {
 public:
  std::string name() const override { return "wiping"; }
  std::string summaryKind() const override { return "wiping_summary"; }

  std::shared_ptr<const TaskSpec> parse(const ExperimentSource& source) const override {
    return std::make_shared<WipingSpec>(parseWipingSpec(source));
  }
  void registerNodes(bt::Factory& factory) const override { registerWipingNodes(factory, nullptr); }

  std::string defaultGroupName(const TaskSpec& spec) const override { return spec.header.name; }
  int trialsPerRun(const TaskSpec&) const override { return 1; }
  std::vector<std::string> runFileSuffixes() const override { return {".jsonl", "-path.csv", "-parts.csv"}; }

  void run(const RunRequest& req) const override {
    // A wiping run is one trial (insertion 0 in --record's terms).
    WipingTrialOptions options;
    if (req.record.captures(req.seed, 0)) options.record_rate_hz = kDefaultRecordRateHz;
    WipingRunResult r = runWipingTrial(specOf(req.spec), req.seed, options);
    if (r.recorder && req.record.keeps(req.seed, 0, r.success)) {
      r.recording_header["group"] = req.group;
      r.recording_header["run_id"] = req.run_id;
      writeTrialFiles(req.log_path, req.run_id, 0, r.recorder->encode(r.recording_header), r.btlog);
    }
    writeRunFiles(fs::path(req.log_path).parent_path().parent_path().string(), req.run_id, req.group, specOf(req.spec), r);
    req.trial_done(!r.error.empty());
  }

  LogStatus inspectLog(const std::string& path) const override {
    LogStatus st;
    const Log log = readLog(path);
    st.torn_tail = log.torn_tail;
    if (log.header.is_null()) return st;
    st.header = true;
    st.run_id = log.header.value("run_id", std::string());
    st.seed = log.header.at("seed").get<std::uint64_t>();
    if (!log.result.is_null()) {
      st.trials = 1;
      st.trial_errors = log.result.at("error").get<std::string>().empty() ? 0 : 1;
      st.steps = log.result.at("steps").get<long long>();
      st.sim_time_s = log.result.at("sim_time_s").get<double>();
    }
    return st;
  }

  Json summarize(const TaskSpec& base, const std::vector<GroupLogs>& groups) const override {
    const WipingSpec& spec = specOf(base);
    Json out = Json::array();
    for (const auto& g : groups) out.push_back(groupSummary(g));
    return {{"kind", "wiping_summary"},
            {"experiment", spec.header.name},
            {"description", spec.header.description},
            {"perception", spec.perception.source == PerceptionSource::camera
                               ? "camera: parts detected in the world's depth images; truth only for metrics"
                               : "oracle: part positions read from the simulator's truth (an upper bound)"},
            {"groups", out},
            {"config", spec.header.experiment_document}};
  }

  std::string table(const Json& summary, bool) const override {
    std::vector<std::pair<std::string, const Json*>> cols;
    for (const auto& g : summary.at("groups")) cols.emplace_back(g.at("name").get<std::string>(), &g);
    return columnsTable(cols);
  }

  std::string compare(const std::vector<std::string>& dirs, const std::vector<Json>& summaries) const override {
    std::vector<std::pair<std::string, const Json*>> cols;
    for (std::size_t d = 0; d < summaries.size(); ++d)
      for (const auto& g : summaries[d].at("groups"))
        cols.emplace_back(dirs[d] + ":" + g.at("name").get<std::string>(), &g);
    return columnsTable(cols);
  }

  std::vector<std::string> plot(const std::string& dir, const Json& summary) const override {
    std::vector<std::string> pngs;
    for (const auto& g : summary.at("groups"))
      for (const auto& seed : g.at("seeds")) {
        const std::string id = runId(g.at("name").get<std::string>(), seed.get<std::uint64_t>());
        const Log log = readLog((fs::path(dir) / "runs" / (id + ".jsonl")).string());
        if (!log.result.is_null()) pngs.push_back(plotWipingRun(dir, id, log.header, log.result));
      }
    return pngs;
  }
};

}  // namespace

std::shared_ptr<const Task> makeTask() { return std::make_shared<WipingTask>(); }

}  // namespace tasks::wiping
