#pragma once
// Result directories with synthetic runs, for the table/compare/plot CLI tests (no physics).
#include <filesystem>
#include <string>

#include "common/atomic_file.hpp"
#include "common/random.hpp"
#include "support/temp_dir.hpp"
#include "tasks/peg_ring/spec.hpp"
#include "tasks/peg_ring/summary.hpp"

namespace harness_test {

/// A run whose insertion i takes base(i) + shift attempts, with seeded jitter.
inline tasks::peg_ring::RunLog syntheticRun(std::uint64_t seed, int insertions, int shift) {
  common::Random rng(seed);
  tasks::peg_ring::RunLog run;
  run.header.seed = seed;
  run.header.policy = "bls";
  run.header.run_id = tasks::peg_ring::runId("bls", seed);
  for (int i = 0; i < insertions; ++i) {
    tasks::peg_ring::TrialRecord t;
    t.insertion = i;
    t.attempts = 1 + (insertions - i) / 10 + static_cast<int>(rng.uniformInt(0, 2)) + shift;
    t.success = t.inserted = true;
    t.start_point_m = {0.5 + 0.001 * std::cos(i), 0.001 * std::sin(i)};
    t.ring_center_m = {0.5, 0.0};
    for (int a = 0; a < t.attempts; ++a) {
      tasks::peg_ring::AttemptRecord r;
      r.point_m = t.start_point_m * (1.0 - double(a) / t.attempts) + t.ring_center_m * (double(a) / t.attempts);
      r.detected_success = r.inserted = a + 1 == t.attempts;
      r.ring_center_m = t.ring_center_m;
      t.attempt_log.push_back(r);
    }
    run.trials.push_back(t);
  }
  return run;
}

/// Writes DIR/summary.json (and runs/*.jsonl) for `seeds` synthetic runs; returns DIR.
inline std::string writeResultDir(const test_support::TempDir& tmp, const std::string& name, int shift,
                                  int seeds = 5, int insertions = 30) {
  const auto dir = tmp.path() / name;
  std::filesystem::create_directories(dir / "runs");
  tasks::peg_ring::PegRingSpec spec;
  spec.header.name = name;
  spec.header.task = "peg_ring";
  spec.table.checkpoints = {0, 5, 10, 20};
  tasks::peg_ring::GroupRuns g{"bls", {}, {}};
  for (int s = 1; s <= seeds; ++s) {
    g.runs.push_back(syntheticRun(static_cast<std::uint64_t>(s), insertions, shift));
    tasks::peg_ring::RunLogWriter w((dir / "runs" / (g.runs.back().header.run_id + ".jsonl")).string());
    w.write(g.runs.back().header);
    for (const auto& t : g.runs.back().trials) w.write(t);
  }
  common::writeFileAtomic((dir / "summary.json").string(), tasks::peg_ring::summarize(spec, {g}).dump(2));
  return dir.string();
}

}  // namespace harness_test
