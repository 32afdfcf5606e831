#pragma once
// The peg-ring task behind the batch runner's interface (tasks/task.hpp): experiment files with
// "task": "peg_ring" (spec.hpp), run logs runs/<run-id>.jsonl (record_json.hpp), summary kind "result"
// (summary.hpp).
#include <memory>

#include "tasks/task.hpp"

namespace tasks::peg_ring {

std::shared_ptr<const Task> makeTask();

}  // namespace tasks::peg_ring
