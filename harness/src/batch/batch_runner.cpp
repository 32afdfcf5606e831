#include "harness/batch/batch_runner.hpp"

#include <atomic>
#include <chrono>
#include <filesystem>
#include <mutex>
#include <optional>
#include <sstream>

#include "common/atomic_file.hpp"
#include "harness/batch/executor.hpp"
#include "harness/batch/isolated_run.hpp"
#include "harness/batch/manifest.hpp"
#include "harness/batch/progress.hpp"
#include "harness/batch/result_writer.hpp"
#include "harness/batch/run_status.hpp"
#include "harness/batch/shard.hpp"
#include "tasks/peg_ring/record_json.hpp"

namespace harness::batch {
namespace {

namespace fs = std::filesystem;
using common::Json;
using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

bool holdsRuns(const std::string& dir) {
  const fs::path runs = fs::path(dir) / "runs";
  return fs::is_directory(runs) && !fs::is_empty(runs);
}

// writeFileAtomic's temporaries ("<file>.tmp.<pid>") that a kill left behind; one batch per directory, so
// none of them can belong to a live writer.
void removeStaleTemporaries(const std::string& dir) {
  for (const fs::path& d : {fs::path(dir), fs::path(dir) / "runs"}) {
    if (!fs::is_directory(d)) continue;
    for (const auto& e : fs::directory_iterator(d))
      if (e.is_regular_file() && e.path().filename().string().find(".tmp.") != std::string::npos) fs::remove(e.path());
  }
}

// The manifest this invocation works under: a new one, or (with --resume) the one on disk, which must
// describe the same batch and shard.
Manifest settleManifest(const BatchOptions& o, Manifest wanted) {
  const std::string path = manifestPath(o.out_dir);
  const bool exists = fs::exists(path);
  if (!o.resume && (exists || holdsRuns(o.out_dir)))
    throw common::InputError({o.out_dir, 0, 0, ""}, "already holds a batch; pass --resume to continue it, or choose another --out");
  removeStaleTemporaries(o.out_dir);
  if (!exists) {
    if (holdsRuns(o.out_dir))
      throw common::InputError({path, 0, 0, ""}, "missing, but runs/ is not empty: cannot tell which batch to resume");
    writeManifest(o.out_dir, wanted);
    return wanted;
  }
  Manifest found = readManifest(o.out_dir);
  const std::string diff = batchDifference(found, wanted);
  if (!diff.empty())
    throw common::InputError({path, 0, 0, diff}, "--resume with different inputs: the " + diff +
                                                     " differs from the one this directory was started with");
  if (found.shard.index != wanted.shard.index || found.shard.count != wanted.shard.count)
    throw common::InputError({path, 0, 0, "shard"}, "--resume of shard " + found.shard.text() + " given --shard " +
                                                        wanted.shard.text());
  return found;
}

void writeTiming(const std::string& dir, const BatchReport& r, int jobs) {
  Json runs = Json::array();
  for (const auto& t : r.timings) runs.push_back({{"run_id", t.run_id}, {"wall_time_s", t.wall_time_s}});
  const Json j = {{"kind", "timing"},
                  {"jobs", jobs},
                  {"wall_time_s", r.wall_time_s},
                  {"runs_executed", r.runs_executed},
                  {"runs_resumed", r.runs_resumed},
                  {"steps_executed", r.steps_executed},
                  {"sim_time_executed_s", r.sim_time_executed_s},
                  {"steps_per_s", r.wall_time_s > 0 ? double(r.steps_executed) / r.wall_time_s : 0.0},
                  {"runs", runs}};
  common::writeFileAtomic((fs::path(dir) / "timing.json").string(), j.dump(2) + "\n");
}

}  // namespace

BatchReport runBatch(const BatchOptions& o, const RunFunction& run_one, std::ostream& progress_out) {
  const auto t0 = Clock::now();
  const Shard shard = o.shard.empty() ? Shard{} : parseShard(o.shard);
  Manifest wanted;
  wanted.source = tasks::loadExperimentSource(o.experiment_path, o.overrides);
  wanted.source.path = fs::absolute(wanted.source.path).lexically_normal().string();
  wanted.source.world_path = fs::absolute(wanted.source.world_path).lexically_normal().string();
  wanted.seeds = batchSeeds(tasks::parseExperimentSpec(wanted.source), o.seeds);
  wanted.shard = shard;
  BatchOptions opts = o;
  if (opts.out_dir.empty()) opts.out_dir = (fs::path("out") / tasks::parseExperimentSpec(wanted.source).name).string();
  wanted.sweep_order = sweepOrderInFile(wanted.source);
  makePlan(wanted.source, wanted.seeds, wanted.sweep_order);  // validate every sweep point before touching --out
  fs::create_directories(fs::path(opts.out_dir) / "runs");
  const Manifest manifest = settleManifest(opts, wanted);
  const BatchPlan plan = planFromManifest(manifest);
  const std::vector<PlannedRun> mine = shardRuns(plan, shard);

  BatchReport report;
  report.runs_total = mine.size();
  long long trials_total = 0;
  for (const auto& r : mine) trials_total += r.trials;
  ProgressReporter progress(progress_out, !opts.quiet && stderrIsTerminal(), mine.size(), trials_total);
  std::vector<PlannedRun> todo;
  for (const auto& run : mine) {
    const RunStatus st = inspectRun(opts.out_dir, run);
    if (st.done()) {
      ++report.runs_resumed;
      progress.resumed(1, st.trials_logged);
    } else {
      discardRun(opts.out_dir, run);
      todo.push_back(run);
    }
  }

  // An InputError inside a run (a bad world key, say) would recur in every run: stop and report it.
  std::atomic<bool> stop{false};
  std::mutex input_error_mutex;
  std::optional<common::InputError> input_error;
  std::vector<double> wall(todo.size(), 0.0);
  const ExecutorReport ex = runTasks(todo.size(), {opts.jobs}, [&](std::size_t i) {
    if (stop) return;
    const PlannedRun& run = todo[i];
    const auto r0 = Clock::now();
    const RunContext ctx{plan.groups.at(run.group), run, runLogPath(opts.out_dir, run),
                         [&](const tasks::peg_ring::TrialRecord& t) { progress.trialDone(!t.error.empty()); }};
    try {
      if (opts.isolate_runs) runIsolated(run_one, ctx);
      else run_one(ctx);
      wall[i] = secondsSince(r0);
      progress.runDone(false);
    } catch (const common::InputError& e) {
      stop = true;
      discardRun(opts.out_dir, run);
      const std::lock_guard<std::mutex> lock(input_error_mutex);
      if (!input_error) input_error = e;
    } catch (const std::exception& e) {
      wall[i] = secondsSince(r0);
      common::writeFileAtomic(runFailurePath(opts.out_dir, run), e.what());
      progress.runDone(true);
      throw;  // counted by the executor; the other runs go on
    }
  });
  progress.finish();
  if (input_error) throw *input_error;

  for (std::size_t i = 0; i < todo.size(); ++i) {
    ++report.runs_executed;
    report.runs_failed += ex.errors[i].empty() ? 0 : 1;
    report.timings.push_back({todo[i].run_id, wall[i]});
    const std::string log = runLogPath(opts.out_dir, todo[i]);
    if (!fs::exists(log) || common::readTextFile(log).find('\n') == std::string::npos) continue;
    const tasks::peg_ring::RunLog run_log = tasks::peg_ring::readRunLog(log);
    report.steps_executed += run_log.header.calibration_steps;
    report.sim_time_executed_s += run_log.header.calibration_sim_time_s;
    for (const auto& t : run_log.trials) {
      ++report.trials_executed;
      report.steps_executed += t.steps;
      report.sim_time_executed_s += t.sim_time_s;
    }
  }
  report.summary = writeResult(opts.out_dir, plan, mine);
  report.wall_time_s = secondsSince(t0);
  writeTiming(opts.out_dir, report, opts.jobs);
  return report;
}

std::string reportScreen(const BatchReport& r) {
  std::ostringstream s;
  s << resultScreen(r.summary);
  s << "runs: " << r.runs_total << " (" << r.runs_executed << " run now, " << r.runs_resumed << " kept from before, "
    << r.runs_failed << " failed)\n";
  s << "wall time " << r.wall_time_s << " s, simulated " << r.sim_time_executed_s << " s, " << r.steps_executed
    << " steps, " << (r.wall_time_s > 0 ? double(r.steps_executed) / r.wall_time_s : 0.0) << " steps/s\n";
  return s.str();
}

}  // namespace harness::batch
