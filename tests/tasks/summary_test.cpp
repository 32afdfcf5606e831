// The summary: window means and t-intervals recomputed independently from synthetic runs; confusion counts.
#include "tasks/peg_ring/summary.hpp"

#include <catch2/catch.hpp>

#include "common/random.hpp"
#include "experiment_fixture.hpp"
#include "tasks/stats.hpp"

using namespace tasks::peg_ring;

namespace {

RunLog syntheticRun(std::uint64_t seed, int insertions) {
  common::Random rng(seed);
  RunLog run;
  run.header.seed = seed;
  run.header.policy = "spiral";
  for (int i = 0; i < insertions; ++i) {
    TrialRecord t;
    t.insertion = i;
    t.attempts = static_cast<int>(rng.uniformInt(1, 12));
    t.success = true;
    t.inserted = true;
    for (int a = 0; a < t.attempts; ++a) {
      AttemptRecord r;
      r.detected_success = a + 1 == t.attempts;
      r.inserted = r.detected_success;
      t.attempt_log.push_back(r);
    }
    run.trials.push_back(t);
  }
  return run;
}

}  // namespace

TEST_CASE("table entries are seed means of window means with a t interval") {
  test_support::TempDir dir;
  auto spec = tasks_test::loadDocument(tasks_test::writeExperiment(dir));
  spec.table.checkpoints = {0, 3, 10};
  spec.table.window = 4;
  GroupRuns g{"spiral", {}, {}};
  for (std::uint64_t s = 1; s <= 4; ++s) g.runs.push_back(syntheticRun(s, 14));
  const auto summary = summarize(spec, {g});
  const auto& table = summary.at("groups")[0].at("table");
  for (std::size_t k = 0; k < 3; ++k) {
    const int c = spec.table.checkpoints[k];
    std::vector<double> per_seed;
    for (const auto& run : g.runs) {
      double sum = 0;
      for (int i = c; i < c + 4; ++i) sum += run.trials[static_cast<std::size_t>(i)].attempts;
      per_seed.push_back(sum / 4);
    }
    double mean = 0, var = 0;
    for (double v : per_seed) mean += v / 4;
    for (double v : per_seed) var += (v - mean) * (v - mean) / 3;
    const double half = 3.1824463 * std::sqrt(var / 4);  // t_{0.975, 3}
    CHECK(table.at("mean_attempts")[k].get<double>() == Approx(mean).epsilon(1e-12));
    CHECK(table.at("ci95")[k][0].get<double>() == Approx(mean - half).epsilon(1e-6));
    CHECK(table.at("ci95")[k][1].get<double>() == Approx(mean + half).epsilon(1e-6));
  }
  // Equal inputs, identical bytes.
  CHECK(summarize(spec, {g}).dump() == summary.dump());
  // The table renders every checkpoint and, with --paper, the paper's column.
  const std::string md = tableMarkdown(summary, true);
  CHECK(md.find("| 10 |") != std::string::npos);
  CHECK(md.find("paper (Table II)") != std::string::npos);
}

TEST_CASE("confusion counts compare the force decision with the ground truth") {
  RunLog run;
  TrialRecord t;
  const bool truth_table[4][2] = {{true, true}, {true, false}, {false, false}, {false, true}};
  for (const auto& row : truth_table)
    for (int repeat = 0; repeat < (row[0] ? 2 : 3); ++repeat) {
      AttemptRecord a;
      a.detected_success = row[0];
      a.inserted = row[1];
      t.attempt_log.push_back(a);
    }
  run.trials.push_back(t);
  const auto d = countDetections({run});
  CHECK(d.true_positive == 2);
  CHECK(d.false_positive == 2);
  CHECK(d.true_negative == 3);
  CHECK(d.false_negative == 3);
}
