#include <cstring>
#include <functional>
#include <iostream>
#include <map>
#include <memory>

#include "bls/broad_learning_system.hpp"
#include "common/json_file.hpp"
#include "dmp/demo.hpp"
#include "dmp/skill_file.hpp"
#include "harness/batch/manifest.hpp"
#include "harness/batch/run_plan.hpp"
#include "harness/commands.hpp"
#include "sim/disturbance_profile.hpp"
#include "sim/world_spec.hpp"
#include "../src/result_dir.hpp"
#include "tasks/node_registry.hpp"

namespace harness {
namespace {

// Every JSON input format names itself with a top-level "kind"; each kind has a parser in its library
// that throws common::InputError on the first problem. A validator parses and discards the result.
using Validator = std::function<void(const std::string& path, const common::Json& document)>;

const std::map<std::string, Validator>& validators() {
  static const std::map<std::string, Validator> table = {
      {"world", [](const std::string& path, const common::Json& doc) { sim::parseWorldSpec(doc, path); }},
      // Exactly what `harness run` checks before it writes anything: every group of the batch, through its task.
      {"experiment", [](const std::string& path, const common::Json&) {
         const tasks::ExperimentSource source = tasks::loadExperimentSource(path);
         batch::makePlan(source, std::nullopt, batch::sweepOrderInFile(source));
       }},
      {"skill", [](const std::string& path, const common::Json& doc) { dmp::skillFromJson(doc, path); }},
      {"bls_model", [](const std::string& path, const common::Json& doc) { bls::BroadLearningSystem::fromJson(doc, path); }},
      {"disturbances", [](const std::string& path, const common::Json& doc) { sim::parseDisturbanceProfile(doc, path); }},
      {"robot", [](const std::string& path, const common::Json&) { sim::readRobotFile(path); }},
      {"batch", [](const std::string& path, const common::Json& doc) { batch::manifestFromJson(doc, path); }},
  };
  return table;
}

}  // namespace

void validateFile(const std::string& path) {
  const auto endsWith = [&](const char* suffix) {
    const std::size_t n = std::strlen(suffix);
    return path.size() >= n && path.compare(path.size() - n, n, suffix) == 0;
  };
  if (endsWith(".xml")) return tasks::validateTreeFile(path);  // throws common::InputError with file and line
  if (endsWith(".csv")) return static_cast<void>(dmp::readDemoCsv(path));  // a demonstration (t, x, y, z...)
  const common::Json doc = common::readJsonFile(path);
  if (!doc.is_object()) throw common::InputError({path, 0, 0, ""}, "expected a JSON object at the top level");
  const auto kind = doc.find("kind");
  if (kind == doc.end() || !kind->is_string())
    throw common::InputError({path, 0, 0, "kind"}, "missing string naming the file's kind");
  // A result summary (its kind is its task's): valid if its task can render its table.
  if (const tasks::Task* task = tasks::findTaskBySummaryKind(kind->get<std::string>()); task != nullptr) {
    if (!doc.contains("groups")) throw common::InputError({path, 0, 0, "groups"}, "missing: not a result summary");
    renderingSummary(path, [&] { return task->table(doc, false); });
    return;
  }
  const auto& table = validators();
  const auto it = table.find(kind->get<std::string>());
  if (it == table.end())
    throw common::InputError({path, 0, 0, "kind"}, "unknown kind '" + kind->get<std::string>() + "'");
  it->second(path, doc);
}

void addValidateCommand(CLI::App& app) {
  auto files = std::make_shared<std::vector<std::string>>();
  auto* cmd = app.add_subcommand("validate", "Check any file the harness reads: worlds, experiments, trees, skills, demos, disturbance profiles, BLS models, batch and result files");
  cmd->add_option("FILE", *files, "Files to check")->required();
  cmd->callback([files] {
    for (const auto& path : *files) {
      validateFile(path);
      std::cout << path << ": ok\n";
    }
  });
}

}  // namespace harness
