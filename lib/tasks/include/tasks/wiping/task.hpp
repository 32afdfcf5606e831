#pragma once
// The wiping task behind the batch runner's interface (tasks/task.hpp): experiment files with
// "task": "wiping" (spec.hpp); one trial per run (the whole cleaning of one part layout); run files
// runs/<id>.jsonl, runs/<id>-path.csv, runs/<id>-parts.csv (run.hpp); summary kind "wiping_summary":
//
//   {kind, experiment, description, perception, groups: [{name, assignments, seeds, runs_count, success,
//    parts_in_zone_fraction, strokes, skill_executions, force_set_n, force_rms_error_n, force_max_n,
//    max_deviation_m, recoveries, recovery_times_s, runs: [per-run result]}], config}
//
// A group aggregates its runs: success = every run cleaned the table; fractions, strokes and skill counts are
// means; the force RMS error is pooled over all samples; maxima over runs; recoveries summed.
#include <memory>

#include "tasks/task.hpp"

namespace tasks::wiping {

std::shared_ptr<const Task> makeTask();

}  // namespace tasks::wiping
