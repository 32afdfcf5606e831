#include "harness/batch/manifest.hpp"

#include <filesystem>

#include "common/atomic_file.hpp"
#include "common/path_probe.hpp"

namespace harness::batch {

namespace fs = std::filesystem;
using common::Json;

Json toJson(const Manifest& m) {
  Json seeds = Json::array();
  for (const auto s : m.seeds) seeds.push_back(s);
  Json j = {{"kind", "batch"},
            {"experiment_path", m.source.path},
            {"world_path", m.source.world_path},
            {"seeds", seeds},
            {"shard", {{"index", m.shard.index}, {"count", m.shard.count}}},
            {"experiment", m.source.experiment},
            {"world", m.source.world}};
  if (!m.sweep_order.empty()) j["sweep_order"] = m.sweep_order;
  return j;
}

Manifest manifestFromJson(const Json& j, const std::string& path) {
  const common::JsonReader r(j, path);
  if (r.string("kind") != "batch") throw r.error("kind", "expected \"batch\" (a file written by harness run)");
  Manifest m;
  m.source.path = r.string("experiment_path");
  m.source.world_path = r.string("world_path");
  const Json& seeds = r.raw("seeds");
  if (!seeds.is_array()) throw r.error("seeds", "expected an array of seeds");
  for (const auto& s : seeds) {
    if (!s.is_number_unsigned()) throw r.error("seeds", "expected non-negative integers");
    m.seeds.push_back(s.get<std::uint64_t>());
  }
  const auto shard = r.object("shard");
  m.shard.count = static_cast<int>(shard.integerInRange("count", 1, 1000000));
  m.shard.index = static_cast<int>(shard.integerInRange("index", 1, m.shard.count));
  shard.finish();
  m.source.experiment = r.raw("experiment");
  m.source.world = r.raw("world");
  if (!m.source.experiment.is_object()) throw r.error("experiment", "expected the experiment document");
  if (!m.source.world.is_object()) throw r.error("world", "expected the world document");
  if (r.has("sweep_order")) m.sweep_order = r.strings("sweep_order");
  r.finish();
  return m;
}

std::string manifestPath(const std::string& result_dir) { return (fs::path(result_dir) / "batch.json").string(); }

Manifest readManifest(const std::string& result_dir) {
  const std::string path = manifestPath(result_dir);
  if (!common::isRegularFile(path))
    throw common::InputError({path, 0, 0, ""}, "not found: " + result_dir + " is not a directory written by harness run");
  return manifestFromJson(common::readJsonFile(path), path);
}

void writeManifest(const std::string& result_dir, const Manifest& m) {
  common::writeFileAtomic(manifestPath(result_dir), toJson(m).dump(2) + "\n");
}

std::string batchDifference(const Manifest& a, const Manifest& b) {
  if (a.source.experiment != b.source.experiment) return "experiment";
  if (a.source.world != b.source.world) return "world";
  if (a.seeds != b.seeds) return "seeds";
  return "";
}

BatchPlan planFromManifest(const Manifest& m) { return makePlan(m.source, m.seeds, m.sweep_order); }

}  // namespace harness::batch
