// Seed intervals of wiping results: the values per run, the t-interval, and the paper's counting.
#include <catch2/catch.hpp>

#include "tasks/wiping/wiping_table.hpp"

namespace {

common::Json run(bool success, int strokes, int started, int s1, int s2, int s3, std::vector<double> recovery_s) {
  common::Json details = common::Json::array();
  for (double t : recovery_s) details.push_back({{"recovery_time_s", t}});
  return {{"success", success},
          {"strokes", strokes},
          {"strokes_started", started},
          {"skill_executions", {{"skill1_transfer", s1}, {"skill2_retreat", s2}, {"skill3_stroke", s3}}},
          {"force_rms_error_n", 0.1 * strokes},
          {"recoveries", recovery_s.size()},
          {"recovery_details", details}};
}

}  // namespace

TEST_CASE("wiping seed intervals: mean, Student-t interval, pooled recoveries, the paper's counting", "[wiping]") {
  // Two drags per run: each resumed stroke is one more skill-3 start and one more skill-2 start.
  const std::vector<common::Json> runs = {run(true, 4, 4, 4, 6, 6, {2.0, 1.5}), run(true, 5, 5, 5, 7, 7, {2.5, -1}),
                                          run(false, 6, 6, 6, 8, 8, {})};
  const common::Json j = tasks::wiping::seedIntervalsJson(runs);
  CHECK(j["runs"] == 3);
  CHECK(j["successes"] == 2);
  CHECK(j["strokes"]["mean"].get<double>() == Approx(5.0));
  // t(0.975, 2) = 4.302653; the strokes' standard deviation is 1, the standard error 1/sqrt(3).
  CHECK(j["strokes"]["hi"].get<double>() - 5.0 == Approx(4.302653 / std::sqrt(3.0)).epsilon(1e-5));
  CHECK(j["skill3_stroke"]["mean"].get<double>() == Approx(7.0));
  CHECK(j["paper_reading_skill3"]["mean"].get<double>() == Approx(5.0));   // strokes, resumes not counted
  CHECK(j["paper_reading_skill12"]["mean"].get<double>() == Approx(12.0)); // skills 1 and 2 together
  CHECK(j["recovery_time_s"]["n"] == 3);  // the unfinished recovery (-1) is left out
  CHECK(j["recovery_time_s"]["mean"].get<double>() == Approx(2.0));
  CHECK_FALSE(j.contains("detection_recall"));  // no camera in these runs
}
