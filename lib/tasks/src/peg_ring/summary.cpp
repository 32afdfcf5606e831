#include "tasks/peg_ring/summary.hpp"

#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

#include "tasks/peg_ring/paper_reference.hpp"
#include "tasks/stats.hpp"

namespace tasks::peg_ring {
namespace {

using common::Json;

Json number(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }
Json interval(const Interval& i) { return Json::array({number(i.lo), number(i.hi)}); }

// Mean of f(trial) over the trials of [c, c + w) that f accepts (returns NaN to skip).
template <typename F>
double windowMean(const RunLog& run, int c, int w, F f) {
  double sum = 0;
  int n = 0;
  for (const auto& t : run.trials) {
    if (t.insertion < c || t.insertion >= c + w) continue;
    const double v = f(t);
    if (!std::isfinite(v)) continue;
    sum += v;
    ++n;
  }
  return n > 0 ? sum / n : std::numeric_limits<double>::quiet_NaN();
}

template <typename F>
Json checkpointTable(const std::vector<RunLog>& runs, const TableSpec& table, F f) {
  Json means = Json::array(), cis = Json::array(), per_seed = Json::array();
  for (int c : table.checkpoints) {
    std::vector<double> values;
    Json seeds = Json::array();
    for (const auto& run : runs) {
      const double v = windowMean(run, c, table.window, f);
      seeds.push_back(number(v));
      if (std::isfinite(v)) values.push_back(v);
    }
    const Interval i = meanInterval(values);
    means.push_back(number(i.mean));
    cis.push_back(interval(i));
    per_seed.push_back(seeds);
  }
  Json checkpoints = Json::array();
  for (int c : table.checkpoints) checkpoints.push_back(c);
  return {{"checkpoints", checkpoints}, {"window", table.window}, {"mean", means}, {"ci95", cis},
          {"per_seed", per_seed}};
}

double firstPointError(const TrialRecord& t) {
  if (t.attempt_log.empty() || !t.attempt_log.front().has_next) return std::numeric_limits<double>::quiet_NaN();
  const auto& a = t.attempt_log.front();
  return (a.next_point_m - a.ring_center_m).norm();
}

Json groupSummary(const PegRingSpec& spec, const GroupRuns& g) {
  Json seeds = Json::array();
  long long trials = 0, errors = 0, successes = 0, inserted = 0, steps = 0;
  double sim_time = 0;
  int max_insertion = -1;
  for (const auto& run : g.runs) {
    seeds.push_back(run.header.seed);
    steps += run.header.calibration_steps;
    sim_time += run.header.calibration_sim_time_s;
    for (const auto& t : run.trials) {
      ++trials;
      errors += t.error.empty() ? 0 : 1;
      successes += t.success ? 1 : 0;
      inserted += t.inserted ? 1 : 0;
      steps += t.steps;
      sim_time += t.sim_time_s;
      max_insertion = std::max(max_insertion, t.insertion);
    }
  }
  Json table = checkpointTable(g.runs, spec.table, [](const TrialRecord& t) { return double(t.attempts); });
  table["mean_attempts"] = table["mean"];
  table.erase("mean");

  Json curve_mean = Json::array(), curve_ci = Json::array();
  for (int i = 0; i <= max_insertion; ++i) {
    std::vector<double> v;
    for (const auto& run : g.runs)
      for (const auto& t : run.trials)
        if (t.insertion == i) v.push_back(t.attempts);
    const Interval iv = meanInterval(v);
    curve_mean.push_back(number(iv.mean));
    curve_ci.push_back(interval(iv));
  }
  const DetectionCounts d = countDetections(g.runs);
  const long long decisions = d.true_positive + d.false_positive + d.true_negative + d.false_negative;
  Json assignments = Json::array();
  for (const auto& a : g.assignments) assignments.push_back(a);
  Json first_error = checkpointTable(g.runs, spec.table, firstPointError);
  first_error.erase("per_seed");
  return {{"name", g.name},
          {"policy", g.runs.empty() ? std::string() : g.runs.front().header.policy},
          {"assignments", assignments},
          {"seeds", seeds},
          {"trials", trials},
          {"errors", errors},
          {"table", table},
          {"curve", {{"mean_attempts", curve_mean}, {"ci95", curve_ci}}},
          {"success_rate", trials > 0 ? Json(double(successes) / double(trials)) : Json(nullptr)},
          {"inserted_rate", trials > 0 ? Json(double(inserted) / double(trials)) : Json(nullptr)},
          {"detection",
           {{"true_positive", d.true_positive},
            {"false_positive", d.false_positive},
            {"true_negative", d.true_negative},
            {"false_negative", d.false_negative},
            {"accuracy", decisions > 0 ? Json(double(d.true_positive + d.true_negative) / double(decisions))
                                       : Json(nullptr)}}},
          {"first_point_error_m", first_error},
          {"steps", steps},
          {"sim_time_s", sim_time}};
}

std::string cell(const Json& mean, const Json& ci) {
  if (mean.is_null()) return "–";
  std::ostringstream s;
  s << std::fixed << std::setprecision(2) << mean.get<double>();
  // .at(), not []: a summary read from a file may be of any shape, and [] past an array's end is undefined
  // where .at() throws (the CLI's one-line error for a malformed summary).
  if (ci.is_array() && !ci.at(0).is_null() && !ci.at(1).is_null())
    s << " ± " << std::setprecision(2) << (ci.at(1).get<double>() - ci.at(0).get<double>()) / 2;
  return s.str();
}

}  // namespace

DetectionCounts countDetections(const std::vector<RunLog>& runs) {
  DetectionCounts d;
  for (const auto& run : runs)
    for (const auto& t : run.trials)
      for (const auto& a : t.attempt_log) {
        if (a.detected_success) (a.inserted ? d.true_positive : d.false_positive)++;
        else (a.inserted ? d.false_negative : d.true_negative)++;
      }
  return d;
}

Json summarize(const PegRingSpec& spec, const std::vector<GroupRuns>& groups) {
  Json gs = Json::array();
  for (const auto& g : groups) gs.push_back(groupSummary(spec, g));
  Json paper_cp = Json::array(), paper_mean = Json::array();
  for (std::size_t i = 0; i < kPaperCheckpoints.size(); ++i) {
    paper_cp.push_back(kPaperCheckpoints[i]);
    paper_mean.push_back(kPaperMeanAttempts[i]);
  }
  return {{"kind", "result"},
          {"experiment", spec.header.name},
          {"task", spec.header.task},
          {"disturbance_profile", spec.disturbance_profile},
          {"statistics", "mean across seeds; ci95 = two-sided 95% Student-t interval over per-seed window means"},
          {"config", {{"experiment", spec.header.experiment_document}, {"world", spec.header.world_document}}},
          {"groups", gs},
          {"paper", {{"checkpoints", paper_cp}, {"mean_attempts", paper_mean}}}};
}

std::string tableMarkdown(const Json& summary, bool paper) {
  const Json& groups = summary.at("groups");
  std::ostringstream out;
  out << "Attempts to a successful insertion, " << summary.value("experiment", std::string()) << " ("
      << summary.value("disturbance_profile", std::string("nominal")) << "): mean ± 95% CI across seeds\n\n";
  out << "| insertions |";
  for (const auto& g : groups) out << ' ' << g.at("name").get<std::string>() << " |";
  if (paper) out << " paper (Table II) |";
  out << "\n|---|";
  for (std::size_t i = 0; i < groups.size(); ++i) out << "---|";
  if (paper) out << "---|";
  out << '\n';
  if (groups.empty()) return out.str();
  const Json& cps = groups[0].at("table").at("checkpoints");
  for (std::size_t k = 0; k < cps.size(); ++k) {
    const int c = cps[k].get<int>();
    out << "| " << c << " |";
    for (const auto& g : groups) {
      const Json& t = g.at("table");
      out << ' ' << (k < t.at("mean_attempts").size() ? cell(t.at("mean_attempts")[k], t.at("ci95").at(k)) : "–")
          << " |";
    }
    if (paper) {
      std::string v = "–";
      for (std::size_t i = 0; i < kPaperCheckpoints.size(); ++i)
        if (kPaperCheckpoints[i] == c) v = cell(kPaperMeanAttempts[i], nullptr);
      out << ' ' << v << " |";
    }
    out << '\n';
  }
  out << "\n| group | seeds | success rate | detection TP/FP/TN/FN | errors |\n|---|---|---|---|---|\n";
  for (const auto& g : groups) {
    const Json& d = g.at("detection");
    std::ostringstream rate;
    if (g.at("success_rate").is_null()) rate << "–";
    else rate << std::fixed << std::setprecision(3) << g.at("success_rate").get<double>();
    out << "| " << g.at("name").get<std::string>() << " | " << g.at("seeds").size() << " | " << rate.str() << " | "
        << d.at("true_positive") << '/' << d.at("false_positive") << '/' << d.at("true_negative") << '/'
        << d.at("false_negative") << " | " << g.at("errors") << " |\n";
  }
  return out.str();
}

}  // namespace tasks::peg_ring
