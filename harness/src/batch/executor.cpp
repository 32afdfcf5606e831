#include "harness/batch/executor.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <thread>

namespace harness::batch {

std::size_t ExecutorReport::failed() const {
  return static_cast<std::size_t>(std::count_if(errors.begin(), errors.end(), [](const auto& e) { return !e.empty(); }));
}

ExecutorReport runTasks(std::size_t n, const ExecutorOptions& options, const std::function<void(std::size_t)>& task) {
  ExecutorReport report;
  report.errors.assign(n, std::string());
  std::atomic<std::size_t> next{0};
  // Each slot of report.errors is written by exactly one worker, so no lock is needed.
  const auto work = [&] {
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
  const std::size_t workers = std::min<std::size_t>(n, static_cast<std::size_t>(std::max(1, options.jobs)));
  if (workers <= 1) {
    work();
    return report;
  }
  std::vector<std::thread> pool;
  pool.reserve(workers);
  for (std::size_t w = 0; w < workers; ++w) pool.emplace_back(work);
  for (auto& t : pool) t.join();
  return report;
}

}  // namespace harness::batch
