#pragma once
// `--shard K/N`: run K of a batch split N ways (a Slurm job array runs one shard per task).
//
// Run i of the batch order belongs to shard (i mod N) + 1. Round-robin rather than contiguous blocks:
// neighbouring runs share a sweep point, and points differ in cost (a spiral search takes more attempts
// than a trained BLS), so dealing them out like cards balances the shards' wall times.
#include <string>
#include <vector>

#include "harness/batch/run_plan.hpp"

namespace harness::batch {

struct Shard {
  int index = 1;  ///< K, 1-based
  int count = 1;  ///< N
  bool whole() const { return count == 1; }
  std::string text() const { return std::to_string(index) + "/" + std::to_string(count); }
};

/// Parses "K/N" with 1 <= K <= N. Throws common::InputError naming --shard.
Shard parseShard(const std::string& text);

bool inShard(const PlannedRun& run, const Shard& shard);

/// The runs of `plan` in `shard`, in batch order.
std::vector<PlannedRun> shardRuns(const BatchPlan& plan, const Shard& shard);

}  // namespace harness::batch
