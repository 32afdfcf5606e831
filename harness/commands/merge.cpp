#include <iostream>
#include <memory>

#include "common/dir_lock.hpp"
#include "harness/batch/merge.hpp"
#include "harness/batch/result_writer.hpp"
#include "harness/commands.hpp"

namespace harness {

void addMergeCommand(CLI::App& app) {
  struct Options {
    std::vector<std::string> shards;
    std::string out;
  };
  auto opt = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("merge", "Join --shard result directories into one result");
  cmd->add_option("SHARD_DIR", opt->shards, "Shard result directories (all N shards of one batch)")->required();
  cmd->add_option("--out", opt->out, "Merged result directory")->required()->check(nonEmptyPath());
  cmd->callback([opt] {
    common::DirLock lock = common::DirLock::acquire(opt->out);  // one writer per result directory
    batch::MergeReport report;
    try {
      report = batch::mergeShards(opt->shards, opt->out);
    } catch (...) {
      lock.releaseAndRemoveIfUnused();
      throw;
    }
    std::cout << "merged " << report.shards << " shards, " << report.runs << " runs into " << opt->out << '\n';
  });
}

}  // namespace harness
