#include "harness/batch/shard.hpp"

#include "common/input_error.hpp"

namespace harness::batch {
namespace {

int parsePositive(const std::string& s, const std::string& whole) {
  if (s.empty() || s.size() > 6 || s.find_first_not_of("0123456789") != std::string::npos)
    throw common::InputError({"--shard", 0, 0, ""}, "expected K/N with integers 1 <= K <= N, found '" + whole + "'");
  return std::stoi(s);
}

}  // namespace

Shard parseShard(const std::string& text) {
  const auto slash = text.find('/');
  if (slash == std::string::npos)
    throw common::InputError({"--shard", 0, 0, ""}, "expected K/N with integers 1 <= K <= N, found '" + text + "'");
  Shard s;
  s.index = parsePositive(text.substr(0, slash), text);
  s.count = parsePositive(text.substr(slash + 1), text);
  if (s.index < 1 || s.count < 1 || s.index > s.count)
    throw common::InputError({"--shard", 0, 0, ""}, "expected K/N with integers 1 <= K <= N, found '" + text + "'");
  return s;
}

bool inShard(const PlannedRun& run, const Shard& shard) {
  return static_cast<int>(run.index % static_cast<std::size_t>(shard.count)) == shard.index - 1;
}

std::vector<PlannedRun> shardRuns(const BatchPlan& plan, const Shard& shard) {
  std::vector<PlannedRun> runs;
  for (const auto& r : plan.runs)
    if (inShard(r, shard)) runs.push_back(r);
  return runs;
}

}  // namespace harness::batch
