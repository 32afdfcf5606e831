#include "harness/batch/run_plan.hpp"

#include <algorithm>
#include <cstdio>
#include <map>

#include "common/json_key_order.hpp"
#include "tasks/peg_ring/records.hpp"

namespace harness::batch {
namespace {

// File names stay well under the 255-byte limit when a sweep value is long (a list of disturbance events):
// a long group keeps a readable prefix and gets a hash of its full name (FNV-1a, 64 bit) to stay unique.
std::string fileRunId(const std::string& group, std::uint64_t seed) {
  constexpr std::size_t kMaxGroupChars = 96;
  if (group.size() <= kMaxGroupChars) return tasks::peg_ring::runId(group, seed);
  std::uint64_t h = 1469598103934665603ULL;
  for (const unsigned char c : group) h = (h ^ c) * 1099511628211ULL;
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  return tasks::peg_ring::runId(group.substr(0, kMaxGroupChars) + "~" + hex, seed);
}

}  // namespace

long long BatchPlan::totalTrials() const {
  long long n = 0;
  for (const auto& r : runs) n += r.trials;
  return n;
}

std::vector<std::uint64_t> batchSeeds(const tasks::ExperimentSpec& base, const std::string& seeds_flag) {
  if (!seeds_flag.empty()) return tasks::parseSeedRange(seeds_flag);
  std::vector<std::uint64_t> seeds;
  for (int i = 0; i < base.seeds.count; ++i) seeds.push_back(base.seeds.first + static_cast<std::uint64_t>(i));
  return seeds;
}

std::vector<std::string> sweepOrderInFile(const tasks::ExperimentSource& source) {
  const auto it = source.experiment.find("sweep");
  if (it == source.experiment.end() || !it->is_object()) return {};
  std::vector<std::string> keys;
  for (const auto& axis : it->items()) keys.push_back(axis.key());
  return common::arrangeInOrder(keys, common::keysInFileOrder(source.path, "/sweep"));
}

BatchPlan makePlan(const tasks::ExperimentSource& source, const std::vector<std::uint64_t>& seeds,
                   const std::vector<std::string>& sweep_order) {
  BatchPlan plan;
  plan.base = tasks::parseExperimentSpec(source);
  // The spec's axes are sorted by key (common::Json objects are); the stable sort keeps that for axes the
  // order does not name.
  const auto rank = [&](const tasks::SweepAxis& a) {
    return std::find(sweep_order.begin(), sweep_order.end(), a.key) - sweep_order.begin();
  };
  std::stable_sort(plan.base.sweep.begin(), plan.base.sweep.end(),
                   [&](const tasks::SweepAxis& a, const tasks::SweepAxis& b) { return rank(a) < rank(b); });
  std::map<std::string, std::string> owner;  // run id -> group name, to catch file-name collisions
  for (const auto& point : tasks::expandSweep(plan.base)) {
    RunGroup group{point.name, point.assignments,
                   point.assignments.empty() ? plan.base : tasks::specForPoint(source, point)};
    // Without a sweep the one group is named after its policy, the column header of table.md.
    if (group.name.empty()) group.name = tasks::policyTypeName(group.spec.policy.type);
    const std::size_t g = plan.groups.size();
    for (const std::uint64_t seed : seeds) {
      PlannedRun run;
      run.index = plan.runs.size();
      run.group = g;
      run.seed = seed;
      run.run_id = fileRunId(group.name, seed);
      run.trials = group.spec.totalInsertions();
      const auto [it, fresh] = owner.emplace(run.run_id, group.name);
      if (!fresh)
        throw common::InputError({source.path, 0, 0, "sweep"},
                                 "sweep points '" + it->second + "' and '" + group.name +
                                     "' give the same run file name '" + run.run_id + "'");
      plan.runs.push_back(std::move(run));
    }
    plan.groups.push_back(std::move(group));
  }
  return plan;
}

}  // namespace harness::batch
