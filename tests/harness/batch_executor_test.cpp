// The worker pool: every task exactly once, failures recorded without stopping the others, real parallelism.
#include <catch2/catch.hpp>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>

#include "harness/batch/executor.hpp"

using namespace harness::batch;

TEST_CASE("every task runs exactly once whatever the number of jobs") {
  for (int jobs : {1, 2, 3, 8}) {
    for (std::size_t n : {0u, 1u, 5u, 40u}) {
      std::vector<std::atomic<int>> hits(n);
      const auto report = runTasks(n, {jobs}, [&](std::size_t i) { ++hits[i]; });
      INFO("jobs " << jobs << " tasks " << n);
      CHECK(report.errors.size() == n);
      CHECK(report.failed() == 0);
      for (auto& h : hits) CHECK(h == 1);
    }
  }
}

TEST_CASE("a throwing task is recorded and the others go on") {
  for (int jobs : {1, 3}) {
    std::atomic<int> ran{0};
    const auto report = runTasks(10, {jobs}, [&](std::size_t i) {
      ++ran;
      if (i % 4 == 1) throw std::runtime_error("task " + std::to_string(i) + " blew up");
    });
    CHECK(ran == 10);
    CHECK(report.failed() == 3);
    CHECK(report.errors[1] == "task 1 blew up");
    CHECK(report.errors[5] == "task 5 blew up");
    CHECK(report.errors[0].empty());
  }
}

TEST_CASE("two jobs run two tasks at the same time") {
  // Each task waits (bounded) until both have started: with one worker the first would time out alone.
  std::atomic<int> started{0};
  std::atomic<int> met{0};
  runTasks(2, {2}, [&](std::size_t) {
    ++started;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
    while (started < 2 && std::chrono::steady_clock::now() < deadline) std::this_thread::yield();
    if (started == 2) ++met;
  });
  CHECK(met == 2);
}
