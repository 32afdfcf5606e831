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
  // it works, and the workers start together and end together: creating or ending a thread takes
  // allocator locks too (its stack, its caches), so that happens only while no task can be forking.
  std::mutex phase_mutex;
  std::condition_variable phase_changed;
  bool all_started = false;
  std::size_t finished = 0;
  const auto worker = [&] {
    {
      std::unique_lock<std::mutex> lock(phase_mutex);
      phase_changed.wait(lock, [&] { return all_started; });
    }
    {
      const ParentActivity activity;
      runTasksInTurn();
    }
    std::unique_lock<std::mutex> lock(phase_mutex);
    if (++finished == workers) phase_changed.notify_all();
    phase_changed.wait(lock, [&] { return finished == workers; });
  };
  std::vector<std::thread> pool;
  pool.reserve(workers);
  for (std::size_t w = 0; w < workers; ++w) pool.emplace_back(worker);
  {
    const std::lock_guard<std::mutex> lock(phase_mutex);
    all_started = true;
  }
  phase_changed.notify_all();
  for (auto& t : pool) t.join();
  return report;
}

}  // namespace harness::batch
