#include "batch_runner.hpp"

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <iostream>
#include <mutex>
#include <thread>

#include "common/atomic_file.hpp"
#include "tasks/experiment_spec.hpp"
#include "tasks/peg_ring/record_json.hpp"
#include "tasks/peg_ring/run.hpp"
#include "tasks/peg_ring/summary.hpp"

namespace harness {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

struct Job {
  std::size_t group = 0;
  std::uint64_t seed = 0;
  std::string log_path;
  tasks::peg_ring::RunTotals totals;
  double wall_s = 0;
  std::exception_ptr error;
};

std::string groupName(const tasks::ExperimentSpec& spec, const tasks::SweepPoint& point) {
  return point.name.empty() ? std::string(tasks::policyTypeName(spec.policy.type)) : point.name;
}

}  // namespace

BatchResult runBatch(const BatchOptions& options) {
  const auto t0 = Clock::now();
  const tasks::ExperimentSource source = tasks::loadExperimentSource(options.experiment, options.sets);
  const tasks::ExperimentSpec base = tasks::parseExperimentSpec(source);
  const auto points = tasks::expandSweep(base);
  std::vector<tasks::ExperimentSpec> specs;
  for (const auto& p : points) specs.push_back(p.assignments.empty() ? base : tasks::specForPoint(source, p));

  std::vector<std::uint64_t> seeds;
  if (!options.seeds.empty()) {
    seeds = tasks::parseSeedRange(options.seeds);
  } else {
    for (int i = 0; i < base.seeds.count; ++i) seeds.push_back(base.seeds.first + static_cast<std::uint64_t>(i));
  }

  BatchResult result;
  result.out_dir = options.out_dir.empty() ? (fs::path("out") / base.name).string() : options.out_dir;
  const fs::path runs_dir = fs::path(result.out_dir) / "runs";
  std::error_code ec;
  fs::create_directories(runs_dir, ec);
  if (ec) throw common::InputError({result.out_dir, 0, 0, ""}, "cannot create the result directory: " + ec.message());

  std::vector<Job> jobs;
  for (std::size_t g = 0; g < specs.size(); ++g)
    for (auto seed : seeds) {
      Job j;
      j.group = g;
      j.seed = seed;
      j.log_path = (runs_dir / (tasks::peg_ring::runId(groupName(specs[g], points[g]), seed) + ".jsonl")).string();
      fs::remove(j.log_path, ec);  // a fresh run replaces an old log (resuming is --resume's job)
      jobs.push_back(std::move(j));
    }

  const unsigned hw = std::max(1u, std::thread::hardware_concurrency());
  const int threads = std::max(1, std::min<int>(options.jobs > 0 ? options.jobs : static_cast<int>(hw),
                                                static_cast<int>(jobs.size())));
  std::atomic<std::size_t> next{0};
  std::atomic<int> done{0};
  std::mutex print_mutex;
  const bool progress = !options.quiet && ::isatty(STDERR_FILENO);
  const auto worker = [&] {
    for (std::size_t k = next++; k < jobs.size(); k = next++) {
      Job& job = jobs[k];
      const auto start = Clock::now();
      try {
        tasks::peg_ring::RunLogWriter writer(job.log_path);
        const std::string group = groupName(specs[job.group], points[job.group]);
        job.totals = tasks::peg_ring::runPegRing(
            specs[job.group], group, job.seed,
            {[&](const tasks::peg_ring::RunHeader& h) { writer.write(h); },
             [&](const tasks::peg_ring::TrialRecord& t) { writer.write(t); }});
      } catch (...) {
        job.error = std::current_exception();
      }
      job.wall_s = std::chrono::duration<double>(Clock::now() - start).count();
      const int n = ++done;
      if (progress) {
        std::lock_guard<std::mutex> lock(print_mutex);
        std::fprintf(stderr, "\r[%d/%zu runs] %s seed %llu: %.1f s   ", n, jobs.size(),
                     groupName(specs[job.group], points[job.group]).c_str(),
                     static_cast<unsigned long long>(job.seed), job.wall_s);
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  if (progress) std::fprintf(stderr, "\n");
  for (const auto& j : jobs)
    if (j.error) std::rethrow_exception(j.error);

  // The summary comes from the logs alone, in sweep-point then seed order.
  std::vector<tasks::peg_ring::GroupRuns> groups;
  for (std::size_t g = 0; g < specs.size(); ++g) {
    tasks::peg_ring::GroupRuns gr{groupName(specs[g], points[g]), points[g].assignments, {}};
    for (const auto& j : jobs)
      if (j.group == g) gr.runs.push_back(tasks::peg_ring::readRunLog(j.log_path));
    groups.push_back(std::move(gr));
  }
  const common::Json summary = tasks::peg_ring::summarize(base, groups);
  const fs::path out(result.out_dir);
  common::writeFileAtomic((out / "summary.json").string(), summary.dump(2) + "\n");
  common::writeFileAtomic((out / "table.md").string(), tasks::peg_ring::tableMarkdown(summary, true));

  result.runs = static_cast<int>(jobs.size());
  common::Json per_run = common::Json::array();
  for (const auto& j : jobs) {
    result.steps += j.totals.steps;
    result.sim_time_s += j.totals.sim_time_s;
    per_run.push_back({{"run", fs::path(j.log_path).stem().string()}, {"wall_s", j.wall_s},
                       {"steps", j.totals.steps}, {"sim_time_s", j.totals.sim_time_s}});
  }
  result.wall_s = std::chrono::duration<double>(Clock::now() - t0).count();
  common::Json timing = {{"wall_s", result.wall_s},
                         {"sim_time_s", result.sim_time_s},
                         {"steps", result.steps},
                         {"steps_per_s", result.steps / std::max(1e-9, result.wall_s)},
                         {"jobs", threads},
                         {"runs", per_run}};
  common::writeFileAtomic((out / "timing.json").string(), timing.dump(2) + "\n");
  return result;
}

}  // namespace harness
