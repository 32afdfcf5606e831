#pragma once
// Which trials `harness run --record SPEC` records:
//   none            nothing (the default)
//   all             every trial
//   failed          every trial that did not succeed (all are captured, the successes dropped at the end)
//   first:N         insertions 0..N-1 of every run
//   S:I[,S:I...]    insertion I of the run with seed S (in every group of a sweep)
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace tasks {

struct RecordSelection {
  enum class Mode { None, All, Failed, First, Ids };
  Mode mode = Mode::None;
  int first = 0;
  std::vector<std::pair<std::uint64_t, int>> ids;  ///< (seed, insertion)

  /// Whether to capture the trial while it runs.
  bool captures(std::uint64_t seed, int insertion) const;
  /// Whether a captured trial is written, knowing how it ended.
  bool keeps(std::uint64_t seed, int insertion, bool success) const;
  bool off() const { return mode == Mode::None; }
};

/// Throws common::InputError (key "--record") with the accepted forms.
RecordSelection parseRecordSelection(const std::string& spec);
/// The spelling parseRecordSelection reads (for batch.json and messages).
std::string toString(const RecordSelection& selection);

}  // namespace tasks
