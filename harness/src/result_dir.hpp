#pragma once
// Reading a result directory written by `harness run` (summary.json, runs/*.jsonl).
#include <string>
#include <vector>

#include "common/json_file.hpp"

namespace harness {

/// DIR/summary.json, checked to be a result summary. Throws common::InputError naming the path.
common::Json readSummary(const std::string& dir);

/// The attempt tables of several result directories side by side, with the difference of each group to
/// the same-named group of the first directory (or its first group) and Welch's 95 % interval over seeds.
std::string compareMarkdown(const std::vector<std::string>& dirs, const std::vector<common::Json>& summaries);

}  // namespace harness
