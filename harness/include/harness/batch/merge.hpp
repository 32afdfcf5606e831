#pragma once
// `harness merge SHARD_DIR... --out DIR`: the shards of one batch (--shard 1/N … N/N) joined into the
// result of the unsharded batch. The run logs are copied byte for byte and the summary is recomputed
// from them in batch order, so DIR/summary.json is byte-identical to that of `harness run` without
// --shard (and DIR/runs/ holds the same files).
#include <string>
#include <vector>

namespace harness::batch {

struct MergeReport {
  std::size_t shards = 0;
  std::size_t runs = 0;
};

/// Throws common::InputError if the directories are not shards of one batch (different inputs, a shard
/// missing or given twice, a count that disagrees), if a shard is unfinished (name the run; finish it
/// with --resume), or if DIR already holds a batch.
MergeReport mergeShards(const std::vector<std::string>& shard_dirs, const std::string& out_dir);

}  // namespace harness::batch
