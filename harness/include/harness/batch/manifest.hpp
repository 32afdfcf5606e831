#pragma once
// RESULT_DIR/batch.json (kind "batch"): what a result directory was started with — the experiment and
// world documents after --set, the seeds, the shard. Written once, atomically, before any run starts.
//
// It is what makes --resume and merge safe: a resume with different inputs, or a merge of shards of
// different batches, is refused rather than silently mixing results. And it is the single source of the
// plan: the summary is always computed from the plan rebuilt from this file, so a fresh run, a resumed
// run and a merge of shards read the same bytes and write the same summary.
#include <cstdint>
#include <string>
#include <vector>

#include "common/json_file.hpp"
#include "harness/batch/run_plan.hpp"
#include "harness/batch/shard.hpp"

namespace harness::batch {

struct Manifest {
  tasks::ExperimentSource source;  ///< paths absolute
  std::vector<std::uint64_t> seeds;
  Shard shard;
  /// The sweep's axes in the order the experiment file writes them (the documents above keep keys sorted).
  /// Empty in files written before it was recorded: those batches were planned in sorted order, and still are.
  std::vector<std::string> sweep_order;
};

common::Json toJson(const Manifest& m);
/// Throws common::InputError naming `path` and the key.
Manifest manifestFromJson(const common::Json& j, const std::string& path);

std::string manifestPath(const std::string& result_dir);
/// Reads RESULT_DIR/batch.json. Throws common::InputError if missing or malformed.
Manifest readManifest(const std::string& result_dir);
void writeManifest(const std::string& result_dir, const Manifest& m);

/// The first of "experiment", "world", "seeds" in which the two batches differ; "" when they are the
/// same batch (shards may differ). The sweep order is not compared: a resume continues the batch in the
/// order it was started with, which its manifest records.
std::string batchDifference(const Manifest& a, const Manifest& b);

/// The plan of the batch the manifest describes (sweep axes in its sweep_order).
BatchPlan planFromManifest(const Manifest& m);

}  // namespace harness::batch
