// The JSON reader (common::parseJsonText: duplicate keys, overflowing numbers, invalid UTF-8, line:column)
// and the parser behind it chosen by the document's "kind", as `harness validate` chooses: world,
// disturbances, skill, BLS model, and a result summary (its task renders the table, as `harness table`,
// which maps the JSON library's exceptions for a summary of the wrong shape to bad input).
// Experiments, which name other files, have their own target (fuzz_experiment).
#include "bls/broad_learning_system.hpp"
#include "common/json_file.hpp"
#include "dmp/skill_file.hpp"
#include "fuzz_support.hpp"
#include "sim/disturbance_profile.hpp"
#include "sim/world_spec.hpp"
#include "tasks/task.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::acceptsOrRejects([&] {
    const common::Json doc = common::parseJsonText(fuzz::text(data, size), "fuzz.json");
    // Whatever the reader accepts can be written back: no invalid UTF-8 got through (dump() would throw).
    (void)doc.dump();
    if (!doc.is_object() || !doc.contains("kind") || !doc["kind"].is_string()) return;
    const std::string kind = doc["kind"].get<std::string>();
    if (kind == "world") (void)sim::parseWorldSpec(doc, "fuzz.json");
    else if (kind == "disturbances") (void)sim::parseDisturbanceProfile(doc, "fuzz.json");
    else if (kind == "skill") (void)dmp::skillFromJson(doc, "fuzz.json");
    else if (kind == "bls_model") (void)bls::BroadLearningSystem::fromJson(doc, "fuzz.json");
    else if (const tasks::Task* task = tasks::findTaskBySummaryKind(kind); task != nullptr)
      try {
        (void)task->table(doc, true);
      } catch (const common::Json::exception&) {
        // A summary of the right kind but the wrong shape: the CLI turns this into its one-line exit 2
        // naming the file (harness/src/result_dir.hpp, renderingSummary).
      }
  });
  return 0;
}
