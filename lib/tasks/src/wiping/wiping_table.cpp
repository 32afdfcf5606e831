#include "tasks/wiping/wiping_table.hpp"

#include <cmath>

#include "tasks/stats.hpp"

namespace tasks::wiping {
namespace {

common::Json intervalJson(const std::vector<double>& values) {
  const Interval i = meanInterval(values);
  auto finiteOrNull = [](double x) { return std::isfinite(x) ? common::Json(x) : common::Json(nullptr); };
  return {{"mean", values.empty() ? common::Json(nullptr) : common::Json(i.mean)},
          {"lo", finiteOrNull(i.lo)},
          {"hi", finiteOrNull(i.hi)},
          {"n", values.size()}};
}

}  // namespace

common::Json seedIntervalsJson(const std::vector<common::Json>& runs) {
  std::vector<double> strokes, s1, s2, s3, paper_s12, paper_s3, force, recoveries, recovery_s, recall, error,
      layout_recall, layout_error;
  int successes = 0;
  for (const auto& r : runs) {
    successes += r.at("success").get<bool>() ? 1 : 0;
    const common::Json& skills = r.at("skill_executions");
    const double n1 = skills.at("skill1_transfer").get<double>(), n2 = skills.at("skill2_retreat").get<double>();
    strokes.push_back(r.at("strokes").get<double>());
    s1.push_back(n1);
    s2.push_back(n2);
    s3.push_back(skills.at("skill3_stroke").get<double>());
    paper_s12.push_back(n1 + n2);
    paper_s3.push_back(r.at("strokes_started").get<double>());
    force.push_back(r.at("force_rms_error_n").get<double>());
    recoveries.push_back(r.at("recoveries").get<double>());
    for (const auto& rec : r.at("recovery_details"))
      if (rec.at("recovery_time_s").get<double>() >= 0) recovery_s.push_back(rec.at("recovery_time_s").get<double>());
    if (r.contains("detection") && r.at("detection").at("frames").get<long long>() > 0) {
      recall.push_back(r.at("detection").at("recall").get<double>());
      error.push_back(r.at("detection").at("median_error_m").get<double>());
      layout_recall.push_back(r.at("layout_detection").at("recall").get<double>());
      layout_error.push_back(r.at("layout_detection").at("median_error_m").get<double>());
    }
  }
  common::Json j = {{"runs", runs.size()},
                    {"successes", successes},
                    {"strokes", intervalJson(strokes)},
                    {"skill1_transfer", intervalJson(s1)},
                    {"skill2_retreat", intervalJson(s2)},
                    {"skill3_stroke", intervalJson(s3)},
                    {"paper_reading_skill12", intervalJson(paper_s12)},
                    {"paper_reading_skill3", intervalJson(paper_s3)},
                    {"force_rms_error_n", intervalJson(force)},
                    {"recoveries", intervalJson(recoveries)},
                    {"recovery_time_s", intervalJson(recovery_s)}};
  if (!recall.empty()) {
    j["detection_recall"] = intervalJson(recall);
    j["detection_median_error_m"] = intervalJson(error);
    j["layout_recall"] = intervalJson(layout_recall);
    j["layout_median_error_m"] = intervalJson(layout_error);
  }
  return j;
}

}  // namespace tasks::wiping
