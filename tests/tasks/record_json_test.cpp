// Run logs: records round-trip bit-exactly; a torn last line (a killed run) is detected, not fatal.
#include "tasks/peg_ring/record_json.hpp"

#include <catch2/catch.hpp>

#include "common/random.hpp"
#include "support/temp_dir.hpp"

using namespace tasks::peg_ring;
using Catch::Matchers::Contains;

namespace {

TrialRecord randomTrial(common::Random& rng, int insertion) {
  TrialRecord t;
  t.insertion = insertion;
  t.ring_center_m = {rng.normal(0.0, 1.0), rng.normal(0.0, 1.0)};
  t.start_point_m = {rng.normal(0.0, 1.0) * 1e-3, rng.normal(0.0, 1.0) / 3};
  t.success = insertion % 2 == 0;
  t.attempts = 3;
  for (int i = 0; i < 3; ++i) {
    AttemptRecord a;
    a.point_m = {rng.normal(0.0, 1.0), rng.normal(0.0, 1.0)};
    a.wrench = Wrench::NullaryExpr([&] { return rng.normal(0.0, 1.0); });
    a.contact = true;
    a.detected_success = i == 2;
    a.wrench_distance_n = std::abs(rng.normal(0.0, 1.0));
    a.inserted = i == 2;
    a.insertion_depth_m = rng.normal(0.0, 1.0) * 1e-3;
    a.ring_center_m = t.ring_center_m;
    a.has_next = i < 2;
    a.next_point_m = {rng.normal(0.0, 1.0), rng.normal(0.0, 1.0)};
    a.has_prediction = i == 0;
    a.prediction_m = {rng.normal(0.0, 1.0), rng.normal(0.0, 1.0)};
    a.end_time_s = 0.1 * i + rng.normal(0.0, 1.0) * 1e-9;
    if (i == 1) a.flange_error_m = {rng.normal() * 1e-5, rng.normal() * 1e-5, rng.normal() * 1e-5};
    t.attempt_log.push_back(a);
  }
  t.disturbances.push_back({"flange_push", 2, 0.25, Eigen::Vector3d(1.0 / 3, 0, -2)});
  if (insertion % 2 == 1) t.grasp = {{rng.normal() * 1e-4, rng.normal() * 1e-4}, {rng.normal() * 1e-3, rng.normal() * 1e-3}};
  t.model_samples = 17;
  t.steps = 12345;
  t.sim_time_s = 12.345000000000001;
  return t;
}

}  // namespace

TEST_CASE("run records round trip bit exactly through the jsonl writer") {
  test_support::TempDir dir;
  common::Random rng(9);
  RunHeader h;
  h.experiment = "e";
  h.group = "policy.type=bls";
  h.seed = 12;
  h.run_id = runId(h.group, h.seed);
  h.policy = "bls";
  h.calibration.push_back({Eigen::Vector2d(0.002, 0), Wrench::Constant(1.0 / 7)});
  h.success_wrench = Wrench::Constant(-2.0 / 3);
  h.calibration_grasp = {{1e-4 / 3, 0}, {0, -2e-3 / 7}};
  std::vector<TrialRecord> trials;
  {
    RunLogWriter w(dir.file("r.jsonl"));
    w.write(h);
    for (int i = 0; i < 5; ++i) {
      trials.push_back(randomTrial(rng, i));
      w.write(trials.back());
    }
  }
  const RunLog log = readRunLog(dir.file("r.jsonl"));
  CHECK_FALSE(log.torn_tail);
  CHECK(log.header.run_id == "policy.type=bls-seed12");
  CHECK(log.header.success_wrench == h.success_wrench);
  CHECK(log.header.calibration[0].wrench == h.calibration[0].wrench);
  CHECK(toJson(log.header).dump() == toJson(h).dump());
  CHECK(log.header.calibration_grasp.tilt_rad == h.calibration_grasp.tilt_rad);
  REQUIRE(log.trials.size() == trials.size());
  for (std::size_t i = 0; i < trials.size(); ++i) {
    CHECK(toJson(log.trials[i]).dump() == toJson(trials[i]).dump());
    CHECK(log.trials[i].grasp.offset_m == trials[i].grasp.offset_m);
    for (std::size_t k = 0; k < 3; ++k) {
      CHECK(log.trials[i].attempt_log[k].wrench == trials[i].attempt_log[k].wrench);  // bitwise doubles
      CHECK(log.trials[i].attempt_log[k].end_time_s == trials[i].attempt_log[k].end_time_s);
      CHECK(log.trials[i].attempt_log[k].flange_error_m == trials[i].attempt_log[k].flange_error_m);
    }
  }
}

TEST_CASE("a torn last line is dropped and flagged while a bad middle line is an error with its line") {
  test_support::TempDir dir;
  common::Random rng(2);
  RunHeader h;
  h.run_id = "x";
  const std::string header = toJson(h).dump() + "\n";
  const std::string trial = toJson(randomTrial(rng, 0)).dump() + "\n";
  dir.write("torn.jsonl", header + trial + trial.substr(0, trial.size() / 2));
  const RunLog log = readRunLog(dir.file("torn.jsonl"));
  CHECK(log.torn_tail);
  CHECK(log.trials.size() == 1);

  dir.write("bad.jsonl", header + "{not json}\n" + trial);
  try {
    readRunLog(dir.file("bad.jsonl"));
    FAIL("no error");
  } catch (const common::InputError& e) {
    CHECK_THAT(e.what(), Contains("bad.jsonl:2"));
  }
}

TEST_CASE("run ids are file safe") {
  CHECK(runId("", 3) == "seed3");
  CHECK(runId("policy.type=bls,world.x=a/b c", 1) == "policy.type=bls_world.x=a_b_c-seed1");
}
