#pragma once
// The result of a batch, computed from the run logs alone, so a resumed or merged batch gives the same
// summary as an uninterrupted one. No timings here: equal inputs give a byte-identical summary.json.
//
// Attempt table (the paper's Table II): for checkpoint c and window w, a seed's value is its mean attempt
// count over insertions [c, c + w); the table shows the mean of the seeds' values and its 95 % Student-t
// interval across seeds (tasks/stats.hpp). An insertion whose budget ran out counts as max_attempts.
#include <string>
#include <vector>

#include "common/json_file.hpp"
#include "tasks/peg_ring/spec.hpp"
#include "tasks/peg_ring/record_json.hpp"

namespace tasks::peg_ring {

/// The runs of one sweep point, in seed order.
struct GroupRuns {
  std::string name;
  std::vector<std::string> assignments;
  std::vector<RunLog> runs;
};

/// Confusion counts of the force-based success decision against the ground truth, over all attempts.
struct DetectionCounts {
  long long true_positive = 0, false_positive = 0, true_negative = 0, false_negative = 0;
};
DetectionCounts countDetections(const std::vector<RunLog>& runs);

/// summary.json: {kind, experiment, config (experiment and world documents), groups: [...], paper}.
common::Json summarize(const PegRingSpec& spec, const std::vector<GroupRuns>& groups);

/// The attempt table(s) of a summary as Markdown: one column per group (mean ± 95 % half-width), and
/// the paper's Table II as the last column when `paper` is set.
std::string tableMarkdown(const common::Json& summary, bool paper);

}  // namespace tasks::peg_ring
