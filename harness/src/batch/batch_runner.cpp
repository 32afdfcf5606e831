#include "harness/batch/batch_runner.hpp"

#include <chrono>
#include <filesystem>
#include <optional>
#include <sstream>

#include "common/atomic_file.hpp"
#include "common/dir_lock.hpp"
#include "common/path_probe.hpp"
#include "harness/batch/manifest.hpp"
#include "harness/commands.hpp"
#include "harness/batch/process_pool.hpp"
#include "harness/batch/progress.hpp"
#include "harness/batch/result_writer.hpp"
#include "harness/batch/run_status.hpp"

namespace harness::batch {
namespace {

namespace fs = std::filesystem;
using common::Json;
using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

bool holdsRuns(const std::string& dir) {
  return common::folderHoldsEntries((fs::path(dir) / "runs").string());
}

// writeFileAtomic's temporaries ("<file>.tmp.<pid>") that a kill left behind; one batch per directory, so
// none of them can belong to a live writer.
void removeStaleTemporaries(const std::string& dir) {
  for (const fs::path& d : {fs::path(dir), fs::path(dir) / "runs"})
    for (const std::string& e : common::folderEntries(d.string()))
      if (fs::path(e).filename().string().find(".tmp.") != std::string::npos && common::isRegularFile(e))
        common::removeFileIfPresent(e);
}

// A folder that holds files but no batch is someone else's: never write results into it. (Its lock file,
// an empty runs/ and temporaries are what a batch killed before writing batch.json leaves.)
void refuseUnrelatedFolder(const std::string& dir) {
  for (const std::string& entry : common::folderEntries(dir)) {
    const std::string name = fs::path(entry).filename().string();
    if (name == common::DirLock::kFileName || name == "runs" || name.find(".tmp.") != std::string::npos) continue;
    throw common::InputError({dir, 0, 0, ""},
                             "is not empty and holds no batch (found '" + name + "'): choose a new or empty --out");
  }
}

// The manifest this invocation works under: a new one, or (with --resume) the one on disk, which must
// describe the same batch and shard. Nothing is written before the checks have passed.
Manifest settleManifest(const BatchOptions& o, const std::string& out_dir, const Manifest& wanted) {
  const std::string path = manifestPath(out_dir);
  const bool exists = common::pathExists(path);
  if (!o.resume && (exists || holdsRuns(out_dir)))
    throw common::InputError({out_dir, 0, 0, ""}, "already holds a batch; pass --resume to continue it, or choose another --out");
  if (!exists) {
    if (holdsRuns(out_dir))
      throw common::InputError({path, 0, 0, ""}, "missing, but runs/ is not empty: cannot tell which batch to resume");
    refuseUnrelatedFolder(out_dir);
    common::makeFolders((fs::path(out_dir) / "runs").string());
    removeStaleTemporaries(out_dir);
    writeManifest(out_dir, wanted);
    return wanted;
  }
  Manifest found = readManifest(out_dir);
  const std::string diff = batchDifference(found, wanted);
  if (!diff.empty())
    throw common::InputError({path, 0, 0, diff}, "--resume with different inputs: the " + diff +
                                                     " differs from the one this directory was started with");
  if (found.shard.index != wanted.shard.index || found.shard.count != wanted.shard.count)
    throw common::InputError({path, 0, 0, "shard"}, "--resume of shard " + found.shard.text() + " given --shard " +
                                                        wanted.shard.text());
  common::makeFolders((fs::path(out_dir) / "runs").string());
  removeStaleTemporaries(out_dir);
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

// The batch in its result directory, whose lock this process holds.
BatchReport runLocked(const BatchOptions& o, const Manifest& wanted, BatchPlan plan, const std::string& out_dir,
                      Clock::time_point t0, std::ostream& progress_out) {
  const Manifest manifest = settleManifest(o, out_dir, wanted);
  // A batch.json written before sweep_order was recorded keeps the sorted order its runs were made in.
  if (manifest.sweep_order != wanted.sweep_order) plan = planFromManifest(manifest);
  const std::vector<PlannedRun> mine = shardRuns(plan, manifest.shard);

  BatchReport report;
  report.task = plan.task;
  report.out_dir = out_dir;
  report.runs_total = mine.size();
  long long trials_total = 0;
  for (const auto& r : mine) trials_total += r.trials;
  ProgressReporter progress(progress_out, !o.quiet && stderrIsTerminal(), mine.size(), trials_total);
  std::vector<PlannedRun> todo;
  for (const auto& run : mine) {
    const RunStatus st = inspectRun(out_dir, plan, run);
    if (st.done()) {
      ++report.runs_resumed;
      progress.resumed(1, st.log.trials);
    } else {
      discardRun(out_dir, plan, run);
      todo.push_back(run);
    }
  }

  // An InputError inside a run (a bad world key, say) would recur in every run: start no more and report it.
  std::optional<common::InputError> input_error;
  const auto outcomes = runInChildren(
      todo.size(), o.jobs,
      [&](std::size_t i, const std::function<void(bool)>& trial_done) {
        const PlannedRun& run = todo[i];
        const RunGroup& group = plan.groups.at(run.group);
        plan.task->run({*group.spec, group.name, run.run_id, run.seed, runLogPath(out_dir, run), trial_done, o.record});
      },
      {[&](std::size_t, bool error) { progress.trialDone(error); },
       [&](std::size_t i, const ChildOutcome& out) {
         const PlannedRun& run = todo[i];
         if (out.kind == ChildOutcome::Kind::InputError) {
           discardRun(out_dir, plan, run);
           if (!input_error) input_error = common::InputError({}, out.message);
           return;
         }
         if (out.kind == ChildOutcome::Kind::Failed) common::writeFileAtomic(runFailurePath(out_dir, run), out.message);
         progress.runDone(out.kind == ChildOutcome::Kind::Failed);
       },
       [&] { return input_error.has_value(); }});
  progress.finish();
  if (input_error) throw *input_error;

  for (std::size_t i = 0; i < todo.size(); ++i) {
    ++report.runs_executed;
    report.runs_failed += outcomes[i].kind == ChildOutcome::Kind::Failed ? 1 : 0;
    report.timings.push_back({todo[i].run_id, outcomes[i].wall_time_s});
    const std::string log = runLogPath(out_dir, todo[i]);
    if (!common::pathExists(log)) continue;
    const tasks::LogStatus st = plan.task->inspectLog(log);
    report.trials_executed += st.trials;
    report.steps_executed += st.steps;
    report.sim_time_executed_s += st.sim_time_s;
  }
  report.summary = writeResult(out_dir, plan, mine);
  report.wall_time_s = secondsSince(t0);
  writeTiming(out_dir, report, o.jobs);
  return report;
}

}  // namespace

BatchReport runBatch(const BatchOptions& o, std::ostream& progress_out) {
  const auto t0 = Clock::now();
  // Parse and validate once, every group, before anything touches --out.
  Manifest wanted;
  wanted.source = tasks::loadExperimentSource(o.experiment_path, o.overrides);
  wanted.source.path = fs::absolute(wanted.source.path).lexically_normal().string();
  wanted.source.world_path = fs::absolute(wanted.source.world_path).lexically_normal().string();
  wanted.sweep_order = sweepOrderInFile(wanted.source);
  wanted.shard = o.shard;
  BatchPlan plan = makePlan(wanted.source, o.seeds, wanted.sweep_order);
  wanted.seeds = plan.seeds;
  const std::string out_dir = o.out_dir.empty() ? (fs::path("out") / plan.base->header.name).string() : o.out_dir;

  // One writer per result directory: locked before anything in it is read, held to the end (a second run or
  // --resume on it is refused, naming this process's pid).
  common::DirLock lock = common::DirLock::acquire(out_dir);
  try {
    return runLocked(o, wanted, std::move(plan), out_dir, t0, progress_out);
  } catch (...) {
    lock.releaseAndRemoveIfUnused();  // refused before writing anything: no folder left behind
    throw;
  }
}

RunVerdict runVerdict(const BatchReport& r) {
  // Failed runs are results too (summary.json lists them), but not a success.
  const auto failed = r.summary.at("errors").at("runs").get<std::size_t>();
  const std::string where = " (see failed_runs in " + r.out_dir + "/summary.json)";
  if (failed > 0 && failed >= r.runs_total) return {kExitAllRunsFailed, "every run failed" + where};
  if (failed > 0) return {kExitSomeRunsFailed, std::to_string(failed) + " of " + std::to_string(r.runs_total) + " runs failed" + where};
  return {};
}

std::string reportScreen(const BatchReport& r) {
  std::ostringstream s;
  s << resultScreen(*r.task, r.summary);
  s << "runs: " << r.runs_total << " (" << r.runs_executed << " run now, " << r.runs_resumed << " kept from before, "
    << r.runs_failed << " failed) -> " << r.out_dir << "\n";
  char line[256];
  std::snprintf(line, sizeof line,
                "wall time %.1f s, simulated time %.1f s (real-time factor %.1f), %lld steps, %.0f steps/s\n",
                r.wall_time_s, r.sim_time_executed_s, r.sim_time_executed_s / std::max(1e-9, r.wall_time_s),
                r.steps_executed, static_cast<double>(r.steps_executed) / std::max(1e-9, r.wall_time_s));
  s << line;
  return s.str();
}

}  // namespace harness::batch
