#include "harness/batch/merge.hpp"

#include <filesystem>
#include <map>

#include "common/atomic_file.hpp"
#include "common/path_probe.hpp"
#include "harness/batch/manifest.hpp"
#include "harness/batch/result_writer.hpp"
#include "harness/batch/run_status.hpp"

namespace harness::batch {

namespace fs = std::filesystem;

MergeReport mergeShards(const std::vector<std::string>& shard_dirs, const std::string& out_dir) {
  if (shard_dirs.empty()) throw common::InputError({"SHARD_DIR", 0, 0, ""}, "no shard directories given");
  std::vector<Manifest> manifests;
  std::map<int, std::string> by_index;
  for (const auto& dir : shard_dirs) {
    manifests.push_back(readManifest(dir));
    const Manifest& m = manifests.back();
    const std::string path = manifestPath(dir);
    if (m.shard.count != manifests.front().shard.count)
      throw common::InputError({path, 0, 0, "shard.count"}, "shard " + m.shard.text() + " of a batch split " +
                                                                std::to_string(m.shard.count) + " ways, but " +
                                                                shard_dirs.front() + " is split " +
                                                                std::to_string(manifests.front().shard.count) + " ways");
    const std::string diff = batchDifference(manifests.front(), m);
    if (!diff.empty())
      throw common::InputError({path, 0, 0, diff}, "not a shard of the same batch as " + shard_dirs.front() +
                                                       ": the " + diff + " differs");
    const auto [it, fresh] = by_index.emplace(m.shard.index, dir);
    if (!fresh)
      throw common::InputError({path, 0, 0, "shard.index"}, "shard " + m.shard.text() + " given twice (also " +
                                                                it->second + ")");
  }
  const int count = manifests.front().shard.count;
  for (int k = 1; k <= count; ++k)
    if (!by_index.count(k))
      throw common::InputError({"SHARD_DIR", 0, 0, ""}, "shard " + std::to_string(k) + "/" + std::to_string(count) +
                                                            " is missing");
  if (common::pathExists(manifestPath(out_dir)) || common::folderHoldsEntries((fs::path(out_dir) / "runs").string()))
    throw common::InputError({out_dir, 0, 0, ""}, "already holds a batch; choose another --out");

  Manifest merged = manifests.front();
  merged.shard = Shard{};
  const BatchPlan plan = planFromManifest(merged);
  // Check every shard first, so a refused merge leaves no half-filled --out behind.
  for (const auto& run : plan.runs)
    for (const auto& [k, dir] : by_index) {
      if (!inShard(run, Shard{k, count})) continue;
      const RunStatus st = inspectRun(dir, plan, run);
      if (!st.done())
        throw common::InputError({runLogPath(dir, run), 0, 0, ""},
                                 std::string("run ") + runStateName(st.state) + " in shard " + Shard{k, count}.text() +
                                     "; finish it with harness run --resume --shard " + Shard{k, count}.text());
    }
  common::makeFolders((fs::path(out_dir) / "runs").string());
  for (const auto& run : plan.runs) {
    const int k = static_cast<int>(run.index % static_cast<std::size_t>(count)) + 1;
    const std::string& dir = by_index.at(k);
    const auto from = runFiles(dir, plan, run), to = runFiles(out_dir, plan, run);
    for (std::size_t f = 0; f < from.size(); ++f) {
      if (!common::pathExists(from[f])) continue;
      std::error_code ec;
      fs::copy_file(from[f], to[f], fs::copy_options::overwrite_existing, ec);
      if (ec) throw common::OutputError(to[f], "cannot copy " + from[f], ec.value());
    }
  }
  writeManifest(out_dir, merged);
  writeResult(out_dir, plan, plan.runs);
  return {shard_dirs.size(), plan.runs.size()};
}

}  // namespace harness::batch
