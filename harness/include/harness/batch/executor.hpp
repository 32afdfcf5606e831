#pragma once
// A fixed pool of worker threads over a list of independent tasks (the runs of a batch).
//
// Determinism does not depend on the pool: each task writes only its own files (runs/<run-id>.jsonl) from
// its own seeded RNG and its own world, and everything shared (summary.json) is computed afterwards from
// those files in batch order. So --jobs N only changes when a task runs, never what it writes.
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace harness::batch {

struct ExecutorOptions {
  int jobs = 1;  ///< worker threads; 1 runs every task on the calling thread
};

/// What became of each task: an empty string if it returned, else the what() of the exception it threw.
/// A throwing task does not stop the others.
struct ExecutorReport {
  std::vector<std::string> errors;  ///< indexed like the tasks
  std::size_t failed() const;
};

/// Runs task(0) … task(n − 1), each exactly once; tasks are started in index order (a worker takes the
/// next index when it is free) and the call returns when all have ended.
ExecutorReport runTasks(std::size_t n, const ExecutorOptions& options, const std::function<void(std::size_t)>& task);

}  // namespace harness::batch
