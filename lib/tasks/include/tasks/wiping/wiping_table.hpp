#pragma once
// Wiping results across seeds (part layouts): per metric the mean and its 95 % Student-t interval over the
// runs (tasks/stats.hpp), for the groups of summary.json (table.md shows them).
//   strokes, skill executions 1/2/3 (each start of its BT action), force RMS error (N), recoveries: one
//   value per run; the paper's reading of its counts: skills 1 and 2 together, and skill 3 once per stroke
//   (a stroke resumed after a drag is the same execution);
//   recovery time (s): one value per recovery that ended back on the track, pooled over the runs;
//   detection recall and median position error: one value per run (camera perception only).
// The success rate is k of n runs.
#include <string>
#include <vector>

#include "common/json_file.hpp"

namespace tasks::wiping {

/// From the runs' result records (resultToJson), as the run logs hold them.
common::Json seedIntervalsJson(const std::vector<common::Json>& run_results);

}  // namespace tasks::wiping
