#include <iostream>
#include <memory>

#include "../src/result_dir.hpp"
#include "harness/commands.hpp"

namespace harness {

std::string compareText(const std::vector<std::string>& dirs, const std::string& against) {
  if (dirs.size() < 2 && against.empty())
    throw common::InputError({"compare", 0, 0, ""}, "two or more result directories, or one with --against GROUP");
  std::vector<common::Json> summaries;
  const tasks::Task* task = nullptr;
  for (const auto& d : dirs) {
    ResultSummary r = readResult(d);
    if (task && r.task != task)
      throw common::InputError({d, 0, 0, ""}, "a " + r.task->name() + " result; " + dirs.front() + " is " +
                                                  task->name() + ": compare results of one task");
    task = r.task;
    summaries.push_back(std::move(r.summary));
  }
  for (std::size_t i = 0; i < dirs.size(); ++i)  // each summary alone first, so the error names the bad one
    renderingSummary(dirs[i] + "/summary.json", [&] { return task->compare({dirs[i]}, {summaries[i]}); });
  std::vector<std::string> labels = dirs;
  if (!against.empty()) {
    // A reference holding only that group: every column then matches it (no other name matches).
    common::Json reference = summaries.front();
    common::Json groups = common::Json::array();
    for (const auto& g : reference.at("groups"))
      if (g.at("name") == against) groups.push_back(g);
    if (groups.empty())
      throw common::InputError({dirs.front(), 0, 0, ""}, "no group named '" + against + "' (--against)");
    reference["groups"] = groups;
    summaries.insert(summaries.begin(), std::move(reference));
    labels.insert(labels.begin(), dirs.front() + " [" + against + "]");
  }
  return task->compare(labels, summaries);
}

void addCompareCommand(CLI::App& app) {
  auto dirs = std::make_shared<std::vector<std::string>>();
  auto* cmd = app.add_subcommand("compare", "Compare result directories side by side, with 95% intervals");
  cmd->add_option("RESULT_DIR", *dirs, "Two or more result directories of one task (one with --against); the first is the reference")
      ->required()
      ->expected(1, -1);
  auto against = std::make_shared<std::string>();
  cmd->add_option("--against", *against,
                  "Compare every group of every directory with this group of the first directory (instead of "
                  "matching groups by name)");
  cmd->callback([dirs, against] { std::cout << compareText(*dirs, *against); });
}

}  // namespace harness
