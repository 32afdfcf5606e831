#include <memory>

#include "harness/commands.hpp"

namespace harness {

void addMergeCommand(CLI::App& app) {
  struct Options {
    std::vector<std::string> shards;
    std::string out;
  };
  auto opt = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("merge", "Join --shard result directories into one result");
  cmd->add_option("SHARD_DIR", opt->shards, "Shard result directories")->required();
  cmd->add_option("--out", opt->out, "Merged result directory")->required();
  cmd->callback([] { throw NotImplemented("merge"); });
}

}  // namespace harness
