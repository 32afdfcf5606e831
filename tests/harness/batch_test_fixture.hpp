#pragma once
// Helpers for the batch tests: an experiment of the test-only touch task (touch_task.hpp) in a temp dir, on
// a tabletop world without parts, so the batch machinery (plan, pool, resume, shards, merge, summary) is
// exercised through the task interface with real, quick physics. Faults are injected through the experiment's
// "faults" object.
#include <string>

#include "common/json_file.hpp"
#include "harness/batch/batch_runner.hpp"
#include "support/temp_dir.hpp"
#include "touch_task.hpp"
#include "support/paths.hpp"

namespace batch_test {

/// `extra` is appended inside the experiment object (", \"sweep\": {...}", ", \"faults\": {...}").
inline std::string writeExperiment(const test_support::TempDir& dir, const std::string& extra = "") {
  touch_test::registerTouchTask();
  common::Json world = common::readJsonFile(test_support::sourceDir() + "/worlds/tabletop.json");
  world.erase("parts");
  dir.write("world.json", world.dump(2));
  return dir.write("exp.json", R"({
  "kind": "experiment", "name": "batch_t", "task": "touch", "world": "world.json",
  "seeds": {"first": 1, "count": 3},
  "touch": {"trials": 3})" + extra + "\n}");
}

inline harness::batch::BatchOptions options(const std::string& experiment, const std::string& out, int jobs = 1) {
  harness::batch::BatchOptions o;
  o.experiment_path = experiment;
  o.out_dir = out;
  o.jobs = jobs;
  o.quiet = true;
  return o;
}

}  // namespace batch_test
