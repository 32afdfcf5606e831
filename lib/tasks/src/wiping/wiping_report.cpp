// The files of one wiping run: its log (JSON Lines) and two CSV files (the pad path, the parts).
#include <filesystem>
#include <iomanip>
#include <sstream>

#include "common/atomic_file.hpp"
#include "tasks/wiping/run.hpp"
#include "tasks/wiping/wiping_table.hpp"

namespace tasks::wiping {
namespace {

namespace fs = std::filesystem;

common::Json vec(const Eigen::Vector3d& v) { return common::Json::array({v.x(), v.y(), v.z()}); }

double recoveryTime(const RecoveryRecord& r) { return r.resumed_s >= 0 ? r.resumed_s - r.detected_s : -1.0; }

common::Json skillCounts(const common::Json& s1, const common::Json& s2, const common::Json& s3) {
  return {{"skill1_transfer", s1}, {"skill2_retreat", s2}, {"skill3_stroke", s3}};
}

common::Json detectionJson(const DetectionStats& d) {
  return {{"frames", d.frames},
          {"visible", d.visible},
          {"matched", d.matched},
          {"missed", d.missed},
          {"false_blobs", d.false_blobs},
          {"occluded", d.occluded},
          {"remembered", d.remembered},
          {"recall", d.recall()},
          {"false_blobs_per_frame", d.falsePerFrame()},
          {"median_error_m", d.errorQuantile_m(0.5)},
          {"p95_error_m", d.errorQuantile_m(0.95)}};
}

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

// The header carries what `harness plot` draws besides the CSVs (no paths: the bytes must not depend on
// where the checkout lives).
std::string runLog(const std::string& run_id, const std::string& group, const WipingSpec& spec,
                   const WipingRunResult& r) {
  std::ostringstream out;
  out << common::Json{{"record", "header"},
                      {"experiment", spec.header.name},
                      {"task", "wiping"},
                      {"group", group},
                      {"run_id", run_id},
                      {"seed", r.seed},
                      {"force_set_n", spec.force.contact_force_n},
                      {"cleaning_start_m", common::Json::array({spec.cleaning.start_m.x(), spec.cleaning.start_m.y()})},
                      {"cleaning_end_m", common::Json::array({spec.cleaning.end_m.x(), spec.cleaning.end_m.y()})}}
             .dump()
      << '\n';
  for (const auto& d : r.disturbances)
    out << common::Json{{"record", "disturbance"}, {"kind", "drag"}, {"start_s", d.start_s},
                        {"duration_s", d.duration_s}, {"displacement_m", vec(d.displacement_m)}}
               .dump()
        << '\n';
  for (const auto& line : r.trace_lines) out << line << '\n';
  for (const auto& line : r.detection_lines) out << line << '\n';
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
          {"force_sq_error_sum", s.force_sq_error_sum},
          {"force_max_n", s.force_max_n},
          {"force_samples", s.force_samples},
          {"force_rms_error_while_dragged_n", s.disturbedForceRmsError_n()},
          {"max_deviation_m", s.max_deviation_m},
          {"recoveries", static_cast<int>(s.recoveries.size())},
          {"recovery_times_s", times},
          {"recovery_details", recoveries},
          {"disturbances", windows},
          {"detection", detectionJson(r.detection)},
          {"layout_detection", detectionJson(r.layout_detection)},
          {"sim_time_s", r.sim_time_s},
          {"steps", r.steps}};
}

void writeRunFiles(const std::string& out_dir, const std::string& run_id, const std::string& group,
                   const WipingSpec& spec, const WipingRunResult& r) {
  const std::string base = (fs::path(out_dir) / "runs" / run_id).string();
  common::writeFileAtomic(base + "-path.csv", pathCsv(r));
  common::writeFileAtomic(base + "-parts.csv", partsCsv(r));
  common::writeFileAtomic(base + ".jsonl", runLog(run_id, group, spec, r));
}

}  // namespace tasks::wiping
