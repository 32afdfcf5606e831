#include "harness/batch/executor.hpp"

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>

#include "harness/batch/isolated_run.hpp"

namespace harness::batch {

std::size_t ExecutorReport::failed() const {
  return static_cast<std::size_t>(std::count_if(errors.begin(), errors.end(), [](const auto& e) { return !e.empty(); }));
}

ExecutorReport runTasks(std::size_t n, const ExecutorOptions& options, const std::function<void(std::size_t)>& task) {
  ExecutorReport report;
  report.errors.assign(n, std::string());
  std::atomic<std::size_t> next{0};
  const std::size_t workers = std::min<std::size_t>(n, static_cast<std::size_t>(std::max(1, options.jobs)));
  // Each slot of report.errors is written by exactly one worker, so no lock is needed.
  const auto runTasksInTurn = [&] {
    for (std::size_t i = next++; i < n; i = next++) {
      try {
        task(i);
      } catch (const std::exception& e) {
        report.errors[i] = e.what()[0] != '\0' ? e.what() : "exception without a message";
      } catch (...) {
        report.errors[i] = "unknown exception";
      }
    }
  };
  if (workers <= 1) {
    runTasksInTurn();
    return report;
  }
  // Tasks may fork (runIsolated), and a fork must not copy a lock some other thread holds at that
  // instant. So each worker holds the fork gate (ParentActivity, harness/batch/isolated_run.hpp) while
  // it works, and the workers start together and end together: a thread's start-up and its exit take
  // allocator locks too (its stack, its caches), so they happen only while no task can be forking:
  // the first task starts when every worker, and the creating thread, have arrived; no worker exits
  // before all are done.
  std::mutex phase_mutex;
  std::condition_variable phase_changed;
  std::size_t arrived = 0, finished = 0;
  const auto meet = [&](std::size_t& count, std::size_t all) {
    std::unique_lock<std::mutex> lock(phase_mutex);
    if (++count == all) phase_changed.notify_all();
    phase_changed.wait(lock, [&] { return count == all; });
  };
  const auto worker = [&] {
    meet(arrived, workers + 1);
    {
      const ParentActivity activity;
      runTasksInTurn();
    }
    meet(finished, workers);
  };
  std::vector<std::thread> pool;
  pool.reserve(workers);
  for (std::size_t w = 0; w < workers; ++w) pool.emplace_back(worker);
  meet(arrived, workers + 1);
  for (auto& t : pool) t.join();
  return report;
}

}  // namespace harness::batch
