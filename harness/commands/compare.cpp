#include <iostream>
#include <memory>

#include "../src/result_dir.hpp"
#include "harness/commands.hpp"

namespace harness {

void addCompareCommand(CLI::App& app) {
  auto dirs = std::make_shared<std::vector<std::string>>();
  auto* cmd = app.add_subcommand("compare", "Compare result directories side by side, with 95% intervals");
  cmd->add_option("RESULT_DIR", *dirs, "Two or more result directories of one task; the first is the reference")
      ->required()
      ->expected(2, -1);
  cmd->callback([dirs] {
    std::vector<common::Json> summaries;
    const tasks::Task* task = nullptr;
    for (const auto& d : *dirs) {
      ResultSummary r = readResult(d);
      if (task && r.task != task)
        throw common::InputError({d, 0, 0, ""}, "a " + r.task->name() + " result; " + dirs->front() + " is " +
                                                    task->name() + ": compare results of one task");
      task = r.task;
      summaries.push_back(std::move(r.summary));
    }
    for (std::size_t i = 0; i < dirs->size(); ++i)  // each summary alone first, so the error names the bad one
      renderingSummary((*dirs)[i] + "/summary.json", [&] { return task->compare({(*dirs)[i]}, {summaries[i]}); });
    std::cout << task->compare(*dirs, summaries);
  });
}

}  // namespace harness
