#pragma once
// Helpers for the batch tests: a valid experiment in a temp dir, and a stand-in run function that writes
// real run logs (tasks::peg_ring::RunLogWriter) with contents drawn from the run's seed and group, so the
// batch machinery (plan, pool, resume, shards, merge, summary) is exercised without the physics.
#include <chrono>
#include <csignal>
#include <random>
#include <string>
#include <thread>

#include "harness/batch/batch_runner.hpp"
#include "support/temp_dir.hpp"
#include "tasks/peg_ring/record_json.hpp"

namespace batch_test {

inline std::string writeExperiment(const test_support::TempDir& dir, const std::string& extra = "") {
  dir.write("world.json", R"({"kind": "world", "contact": {"model": "linear"}, "noise": 0.0})");
  dir.write("tree.xml", "<root BTCPP_format=\"4\"/>");
  for (const char* s : {"s1.json", "s2.json", "s3.json"}) dir.write(s, "{}");
  return dir.write("exp.json", R"({
  "kind": "experiment", "name": "batch_t", "task": "peg_ring",
  "world": "world.json", "tree": "tree.xml",
  "skills": {"transfer": "s1.json", "descend": "s2.json", "retract": "s3.json"},
  "seeds": {"first": 1, "count": 3},
  "policy": {"type": "spiral"},
  "table": {"checkpoints": [0, 2], "window": 2},
  "trials": {"insertions": 3, "max_attempts": 7})" + extra + "\n}");
}

/// Attempts and points drawn from (seed, group name); the failing trial `fail_insertion` (if >= 0) gets
/// an error, and the run throws after `throw_after` trials (if >= 0). `trial_sleep` slows it for kill tests.
struct FakeRun {
  int fail_insertion = -1;
  std::string throw_in_group = "\x01";  ///< group whose runs throw after one trial
  std::string crash_in_group = "\x01";  ///< group whose runs die of SIGSEGV after one trial
  std::chrono::milliseconds trial_sleep{0};

  void operator()(const harness::batch::RunContext& ctx) const {
    using namespace tasks::peg_ring;
    std::mt19937_64 rng(ctx.run.seed * 1000003ULL + std::hash<std::string>{}(ctx.group.name));
    std::uniform_real_distribution<double> u(-0.005, 0.005);
    RunLogWriter log(ctx.log_path);
    RunHeader h;
    h.experiment = ctx.group.spec.name;
    h.group = ctx.group.name;
    h.run_id = ctx.run.run_id;
    h.seed = ctx.run.seed;
    h.policy = tasks::policyTypeName(ctx.group.spec.policy.type);
    h.success_wrench << u(rng), u(rng), u(rng), u(rng), u(rng), u(rng);
    h.calibration_steps = 100;
    log.write(h);
    for (int i = 0; i < ctx.run.trials; ++i) {
      if (ctx.group.name == throw_in_group && i == 1) throw std::runtime_error("physics blew up in calibration");
      if (ctx.group.name == crash_in_group && i == 1) std::raise(SIGSEGV);
      TrialRecord t;
      t.insertion = i;
      t.attempts = 1 + static_cast<int>(rng() % 7);
      for (int a = 0; a < t.attempts; ++a) {
        AttemptRecord rec;
        rec.point_m = {u(rng), u(rng)};
        rec.wrench << u(rng), u(rng), u(rng), u(rng), u(rng), u(rng);
        rec.detected_success = a + 1 == t.attempts;
        rec.inserted = rec.detected_success;
        t.attempt_log.push_back(rec);
      }
      t.success = true;
      t.inserted = true;
      t.steps = 1000 + static_cast<long long>(rng() % 100);
      t.sim_time_s = 0.001 * double(t.steps);
      if (i == fail_insertion) t.error = "simulated physics blow-up at step 17";
      std::this_thread::sleep_for(trial_sleep);
      log.write(t);
      ctx.trial_done(t);
    }
  }
};

inline harness::batch::BatchOptions options(const std::string& experiment, const std::string& out, int jobs = 1) {
  harness::batch::BatchOptions o;
  o.experiment_path = experiment;
  o.out_dir = out;
  o.jobs = jobs;
  o.quiet = true;
  return o;
}

}  // namespace batch_test
