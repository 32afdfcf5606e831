#pragma once
// `harness run`: expands the sweep, runs every (sweep point, seed) on a pool of threads, each run with its
// own World, policy and RNG and its own log file, then builds the summary from the logs alone. The result
// does not depend on the number of threads: runs share nothing and are summarized in a fixed order.
#include <string>
#include <vector>

namespace harness {

struct BatchOptions {
  std::string experiment;
  std::string out_dir;  ///< default: out/<experiment name>
  std::vector<std::string> sets;
  std::string seeds;  ///< "A..B"; default: the experiment's seeds
  int jobs = 0;       ///< 0: one per hardware thread
  bool quiet = false;
};

struct BatchResult {
  std::string out_dir;
  int runs = 0;
  long long steps = 0;
  double sim_time_s = 0;
  double wall_s = 0;
};

/// Runs the batch and writes out_dir/{runs/*.jsonl, summary.json, table.md, timing.json}.
BatchResult runBatch(const BatchOptions& options);

}  // namespace harness
