#pragma once
// The wiping task behind the harness CLI: `harness run` and `harness validate` hand wiping
// experiments (task "wiping") to these two functions.
#include <string>
#include <vector>

namespace tasks::wiping {

struct WipingCommandOptions {
  std::string experiment;            ///< experiment file
  std::string out_dir;               ///< default: out/<experiment name>
  std::string seeds;                 ///< "A..B" or "A"; empty: the experiment's
  std::vector<std::string> sets;     ///< --set key.path=value (world.* goes to the world file)
  bool quiet = false;
};

/// True if the experiment file's "task" is "wiping" (InputError if it is not readable JSON).
bool isWipingExperimentFile(const std::string& path);

/// Runs the experiment, writes the result directory and prints its summary (one line per run and the
/// aggregate) to stdout. Throws common::InputError for bad input.
void runWipingCommand(const WipingCommandOptions& options);

/// Checks a wiping experiment and everything it names: its world (lib/sim), its three skills
/// (lib/dmp), its tree against the wiping nodes (lib/bt). Throws common::InputError.
void validateWipingExperiment(const std::string& path);

}  // namespace tasks::wiping
