// The result directory of a wiping experiment: summary.json, timing.json, run logs, path CSVs, plots.
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "common/atomic_file.hpp"
#include "tasks/wiping/wiping_runner.hpp"

namespace tasks::wiping {
namespace {

namespace fs = std::filesystem;

common::Json vec(const Eigen::Vector3d& v) { return common::Json::array({v.x(), v.y(), v.z()}); }

double recoveryTime(const RecoveryRecord& r) { return r.resumed_s >= 0 ? r.resumed_s - r.detected_s : -1.0; }

common::Json skillCounts(const common::Json& s1, const common::Json& s2, const common::Json& s3) {
  return {{"skill1_transfer", s1}, {"skill2_retreat", s2}, {"skill3_stroke", s3}};
}

std::string seedName(std::uint64_t seed) { return "seed-" + std::to_string(seed); }

std::string pathCsv(const WipingRunResult& r) {
  std::ostringstream out;
  out << std::setprecision(9) << "t_s,x,y,z,skill,disturbed,normal_force_n\n";
  for (const auto& s : r.path)
    out << s.t_s << ',' << s.pad_m.x() << ',' << s.pad_m.y() << ',' << s.pad_m.z() << ',' << s.skill << ','
        << (s.disturbed ? 1 : 0) << ',' << s.normal_force_n << '\n';
  return out.str();
}

std::string partsCsv(const WipingRunResult& r) {
  std::ostringstream out;
  out << std::setprecision(9) << "x0,y0,z0,x1,y1,z1\n";
  for (std::size_t i = 0; i < r.parts_initial_m.size() && i < r.parts_final_m.size(); ++i) {
    const auto& a = r.parts_initial_m[i];
    const auto& b = r.parts_final_m[i];
    out << a.x() << ',' << a.y() << ',' << a.z() << ',' << b.x() << ',' << b.y() << ',' << b.z() << '\n';
  }
  return out.str();
}

std::string runLog(const WipingExperimentSpec& spec, const WipingRunResult& r) {
  std::ostringstream out;
  out << common::Json{{"record", "header"}, {"experiment", spec.name}, {"task", "wiping"}, {"seed", r.seed},
                      {"world", spec.world_path}, {"tree", spec.tree_path}}
             .dump()
      << '\n';
  for (const auto& d : r.disturbances)
    out << common::Json{{"record", "disturbance"}, {"kind", "drag"}, {"start_s", d.start_s},
                        {"duration_s", d.duration_s}, {"displacement_m", vec(d.displacement_m)}}
               .dump()
        << '\n';
  for (const auto& line : r.trace_lines) out << line << '\n';
  out << common::Json{{"record", "result"}, {"result", resultToJson(r)}}.dump() << '\n';
  return out.str();
}

}  // namespace

common::Json resultToJson(const WipingRunResult& r) {
  const WipingStats& s = r.stats;
  common::Json recoveries = common::Json::array(), times = common::Json::array(), windows = common::Json::array();
  for (const auto& rec : s.recoveries) {
    recoveries.push_back({{"detected_s", rec.detected_s}, {"returned_s", rec.returned_s},
                          {"resumed_s", rec.resumed_s}, {"recovery_time_s", recoveryTime(rec)},
                          {"max_deviation_m", rec.max_deviation_m}});
    times.push_back(recoveryTime(rec));
  }
  for (const auto& d : r.disturbances)
    windows.push_back({{"start_s", d.start_s}, {"duration_s", d.duration_s}, {"displacement_m", vec(d.displacement_m)}});
  return {{"seed", r.seed},
          {"success", r.success},
          {"tree_status", r.tree_status},
          {"error", r.error},
          {"parts", r.parts},
          {"parts_in_zone", r.parts_in_zone},
          {"parts_in_zone_fraction", r.parts > 0 ? static_cast<double>(r.parts_in_zone) / r.parts : 1.0},
          {"strokes", s.strokes_completed},
          {"strokes_started", s.strokes_started},
          {"skill_executions", skillCounts(s.skill_starts[0], s.skill_starts[1], s.skill_starts[2])},
          {"skill2_replans", s.skill2_replans},
          {"force_rms_error_n", s.forceRmsError_n()},
          {"force_max_n", s.force_max_n},
          {"force_samples", s.force_samples},
          {"force_rms_error_while_dragged_n", s.disturbedForceRmsError_n()},
          {"max_deviation_m", s.max_deviation_m},
          {"recoveries", static_cast<int>(s.recoveries.size())},
          {"recovery_times_s", times},
          {"recovery_details", recoveries},
          {"disturbances", windows},
          {"sim_time_s", r.sim_time_s},
          {"steps", r.steps}};
}

common::Json summaryToJson(const WipingExperimentSpec& spec, const std::vector<WipingRunResult>& runs) {
  bool success = !runs.empty();
  double fraction = 0, strokes = 0, s1 = 0, s2 = 0, s3 = 0, sq = 0, fmax = 0, dmax = 0;
  long long samples = 0;
  int recoveries = 0;
  common::Json times = common::Json::array(), per_run = common::Json::array();
  for (const auto& r : runs) {
    const WipingStats& s = r.stats;
    success = success && r.success;
    fraction += r.parts > 0 ? static_cast<double>(r.parts_in_zone) / r.parts : 1.0;
    strokes += s.strokes_completed;
    s1 += s.skill_starts[0];
    s2 += s.skill_starts[1];
    s3 += s.skill_starts[2];
    sq += s.force_sq_error_sum;
    samples += s.force_samples;
    fmax = std::max(fmax, s.force_max_n);
    dmax = std::max(dmax, s.max_deviation_m);
    recoveries += static_cast<int>(s.recoveries.size());
    for (const auto& rec : s.recoveries) times.push_back(recoveryTime(rec));
    per_run.push_back(resultToJson(r));
  }
  const double n = runs.empty() ? 1.0 : static_cast<double>(runs.size());
  return {{"kind", "wiping_summary"},
          {"experiment", spec.name},
          {"description", spec.description},
          {"perception", "part positions read from the simulator's ground truth (no camera model)"},
          {"runs_count", runs.size()},
          {"success", success},
          {"parts_in_zone_fraction", fraction / n},
          {"strokes", strokes / n},
          {"skill_executions", skillCounts(s1 / n, s2 / n, s3 / n)},
          {"force_set_n", spec.force.contact_force_n},
          {"force_rms_error_n", samples > 0 ? std::sqrt(sq / static_cast<double>(samples)) : 0.0},
          {"force_max_n", fmax},
          {"max_deviation_m", dmax},
          {"recoveries", recoveries},
          {"recovery_times_s", times},
          {"runs", per_run},
          {"config", spec.experiment_document}};
}

std::vector<WipingRunResult> runWipingExperiment(const WipingExperimentSpec& spec, const WipingRunOptions& options) {
  std::vector<std::uint64_t> seeds = options.seeds;
  if (seeds.empty())
    for (int i = 0; i < spec.seed_count; ++i) seeds.push_back(spec.first_seed + static_cast<std::uint64_t>(i));
  const fs::path out = options.out_dir.empty() ? fs::path("results") / "wiping" / spec.name : fs::path(options.out_dir);
  fs::create_directories(out / "runs");
  std::vector<WipingRunResult> runs;
  common::Json timing = {{"runs", common::Json::array()}};
  double wall = 0, sim = 0;
  long long steps = 0;
  for (const auto seed : seeds) {
    runs.push_back(runWipingTrial(spec, seed));
    const WipingRunResult& r = runs.back();
    const std::string base = (out / "runs" / seedName(seed)).string();
    common::writeFileAtomic(base + ".jsonl", runLog(spec, r));
    common::writeFileAtomic(base + "-path.csv", pathCsv(r));
    common::writeFileAtomic(base + "-parts.csv", partsCsv(r));
    if (options.plots) {
      std::string message;
      if (!plotWipingRun(out.string(), r, spec, message) && !options.quiet) std::cerr << "plot: " << message << '\n';
    }
    wall += r.wall_s;
    sim += r.sim_time_s;
    steps += r.steps;
    timing["runs"].push_back({{"seed", seed}, {"wall_s", r.wall_s}, {"sim_time_s", r.sim_time_s}, {"steps", r.steps},
                              {"steps_per_second", r.wall_s > 0 ? static_cast<double>(r.steps) / r.wall_s : 0.0}});
    if (!options.quiet)
      std::cerr << spec.name << " seed " << seed << ": " << (r.success ? "clean" : "NOT clean") << ", "
                << r.parts_in_zone << "/" << r.parts << " parts in the end zone, " << r.stats.strokes_completed
                << " strokes, " << r.stats.recoveries.size() << " recoveries, " << r.sim_time_s << " s simulated in "
                << r.wall_s << " s" << (r.error.empty() ? "" : " (" + r.error + ")") << '\n';
  }
  timing["wall_s"] = wall;
  timing["sim_time_s"] = sim;
  timing["steps"] = steps;
  timing["steps_per_second"] = wall > 0 ? static_cast<double>(steps) / wall : 0.0;
  common::writeFileAtomic((out / "summary.json").string(), summaryToJson(spec, runs).dump(2) + "\n");
  common::writeFileAtomic((out / "timing.json").string(), timing.dump(2) + "\n");
  return runs;
}

}  // namespace tasks::wiping
