#pragma once
// The runs of a batch: every sweep point (a group) times every seed, in one fixed order.
//
// Order is group-major (the sweep's product order of tasks::expandSweep, then seeds ascending). Every
// derived thing — shard membership, the order in which run logs are read into summary.json, the order
// of groups in the summary — comes from this order, never from the order in which runs finish.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "tasks/experiment_spec.hpp"

namespace harness::batch {

/// One sweep point: the experiment with the point's assignments applied (validated).
struct RunGroup {
  std::string name;                      ///< the sweep point's name; the policy's name without a sweep
  std::vector<std::string> assignments;  ///< as --set strings
  tasks::ExperimentSpec spec;
};

/// One run: a group and a seed. Its log is runs/<run_id>.jsonl.
struct PlannedRun {
  std::size_t index = 0;  ///< position in the batch order (0-based)
  std::size_t group = 0;  ///< index into BatchPlan::groups
  std::uint64_t seed = 0;
  /// tasks::peg_ring::runId(group name, seed); a group name over 96 characters is cut and suffixed with
  /// a hash of the whole name, so file names stay short and unique. Run functions must log this id.
  std::string run_id;
  int trials = 0;  ///< insertions this run performs (its group's spec.totalInsertions())
};

struct BatchPlan {
  tasks::ExperimentSpec base;  ///< the experiment without sweep assignments (the summary's config echo)
  std::vector<RunGroup> groups;
  std::vector<PlannedRun> runs;
  long long totalTrials() const;
};

/// The seeds of a batch: `seeds_flag` ("A..B" or "A", as --seeds) if not empty, else the file's seeds.
std::vector<std::uint64_t> batchSeeds(const tasks::ExperimentSpec& base, const std::string& seeds_flag);

/// Expands the sweep of `source` and validates every point's spec up front, so a bad sweep value fails
/// before any run starts. Throws common::InputError (also when two groups map to the same run id).
/// The axes are taken in `sweep_order` (see sweepOrderInFile); axes it does not name follow in sorted
/// order, which is all of them when it is empty.
BatchPlan makePlan(const tasks::ExperimentSource& source, const std::vector<std::uint64_t>& seeds,
                   const std::vector<std::string>& sweep_order = {});

/// The sweep's axes in the order the experiment file `source.path` writes them. The parsed documents
/// (common::Json) keep keys sorted, so the file is read again for its order; an axis the file does not
/// hold (a whole `sweep` given by --set) comes after, sorted.
std::vector<std::string> sweepOrderInFile(const tasks::ExperimentSource& source);

}  // namespace harness::batch
