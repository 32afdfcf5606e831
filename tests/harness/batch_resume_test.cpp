// Crash safety: --jobs N gives the bytes of --jobs 1; kill -9 at any moment, then --resume, gives the
// bytes of an uninterrupted batch; torn last lines are detected; failures are recorded and counted.
#include <catch2/catch.hpp>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <sstream>

#include "batch_test_fixture.hpp"
#include "common/input_error.hpp"
#include "harness/batch/run_status.hpp"

using namespace harness::batch;
using test_support::readAll;
namespace fs = std::filesystem;

namespace {

const char* kResumeSweep = R"(, "sweep": {"touch.speed_m_per_s": [0.05, 0.1]})";

BatchReport run(const std::string& exp, const std::string& out, int jobs, bool resume = false) {
  auto o = batch_test::options(exp, out, jobs);
  o.resume = resume;
  std::ostringstream progress;
  return runBatch(o, progress);
}

// Every file of the result that must not depend on how it was produced.
std::map<std::string, std::string> deterministicFiles(const std::string& dir) {
  INFO("files of " << dir);
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    const std::string name = fs::relative(e.path(), dir).string();
    if (e.is_regular_file() && name != "timing.json") files[name] = readAll(e.path().string());
  }
  for (const auto& [name, text] : files) UNSCOPED_INFO(name);
  return files;
}

}  // namespace

TEST_CASE("results are byte-identical whatever the number of jobs") {
  test_support::TempDir dir;
  const auto exp = batch_test::writeExperiment(dir, kResumeSweep);
  run(exp, dir.file("j1"), 1);
  for (int jobs : {2, 3, 6}) {
    const std::string out = dir.file("j" + std::to_string(jobs));
    const auto report = run(exp, out, jobs);
    CHECK(report.runs_executed == 6);
    CHECK(deterministicFiles(out) == deterministicFiles(dir.file("j1")));
  }
  CHECK(fs::exists(dir.file("j1/timing.json")));
  CHECK(readAll(dir.file("j1/summary.json")).find("wall_time") == std::string::npos);
}

TEST_CASE("kill -9 at any moment then resume gives the uninterrupted bytes") {
  test_support::TempDir dir;
  const auto exp = batch_test::writeExperiment(dir, std::string(kResumeSweep) + R"(, "faults": {"trial_sleep_ms": 25})");
  run(exp, dir.file("reference"), 2);
  const auto reference = deterministicFiles(dir.file("reference"));
  // 6 runs x 3 trials x 25 ms on 2 workers: about 250 ms. Kill at spread-out moments, one before any record.
  for (int delay_ms : {0, 20, 70, 130, 190, 240}) {
    const std::string out = dir.file("killed" + std::to_string(delay_ms));
    const pid_t child = ::fork();
    REQUIRE(child >= 0);
    if (child == 0) {
      try {
        run(exp, out, 2);
      } catch (...) {
        ::_exit(3);
      }
      ::_exit(0);
    }
    ::usleep(static_cast<useconds_t>(delay_ms) * 1000);
    ::kill(child, SIGKILL);
    int status = 0;
    ::waitpid(child, &status, 0);
    INFO("killed after " << delay_ms << " ms");
    if (!fs::exists(out + "/batch.json")) {
      // Killed before the manifest: nothing to resume, a plain run starts it.
      CHECK_FALSE((fs::exists(out + "/runs") && !fs::is_empty(out + "/runs")));
      run(exp, out, 2, false);
    } else {
      const auto report = run(exp, out, 2, true);
      CHECK(report.runs_resumed + report.runs_executed == 6);
    }
    CHECK(deterministicFiles(out) == reference);
  }
}

TEST_CASE("a torn last line is detected and its run redone") {
  test_support::TempDir dir;
  const auto exp = batch_test::writeExperiment(dir);
  const std::string out = dir.file("out");
  run(exp, out, 1);
  const auto reference = deterministicFiles(out);
  const auto source = tasks::loadExperimentSource(exp);
  const auto plan = makePlan(source, std::nullopt);
  const std::string log = runLogPath(out, plan.runs[1]);
  const std::string text = readAll(log);
  // Cut the file inside its third trial record, as a kill during the write would.
  std::size_t cut = 0;
  for (int line = 0; line < 3; ++line) cut = text.find('\n', cut) + 1;
  cut += 20;
  std::ofstream(log, std::ios::binary | std::ios::trunc) << text.substr(0, cut);
  const RunStatus st = inspectRun(out, plan, plan.runs[1]);
  CHECK(st.state == RunState::Incomplete);
  CHECK(st.log.torn_tail);
  CHECK(st.log.trials == 2);
  CHECK(inspectRun(out, plan, plan.runs[0]).state == RunState::Complete);
  fs::remove(out + "/summary.json");
  const auto report = run(exp, out, 1, true);
  CHECK(report.runs_resumed == 2);
  CHECK(report.runs_executed == 1);
  CHECK(deterministicFiles(out) == reference);
}

TEST_CASE("resume refuses other inputs and a plain run refuses a used directory") {
  test_support::TempDir dir;
  const auto exp = batch_test::writeExperiment(dir);
  const std::string out = dir.file("out");
  run(exp, out, 1);
  CHECK_THROWS_AS(run(exp, out, 1), common::InputError);
  auto o = batch_test::options(exp, out);
  o.resume = true;
  o.overrides = {"touch.threshold_n=3"};
  std::ostringstream progress;
  CHECK_THROWS_WITH(runBatch(o, progress), Catch::Matchers::Contains("experiment differs"));
  o.overrides = {};
  o.seeds = tasks::parseSeedRange("1..4");
  CHECK_THROWS_WITH(runBatch(o, progress), Catch::Matchers::Contains("seeds differs"));
  o.seeds.reset();
  o.shard = parseShard("1/2");
  CHECK_THROWS_AS(runBatch(o, progress), common::InputError);
}

TEST_CASE("failed trials and failed runs are recorded and counted and the batch goes on") {
  test_support::TempDir dir;
  const auto exp = batch_test::writeExperiment(
      dir, std::string(kResumeSweep) + R"(, "faults": {"error_trial": 2, "throw_in_group": "touch.speed_m_per_s=0.1"})");
  const auto report = run(exp, dir.file("out"), 2);
  CHECK(report.runs_executed == 6);
  CHECK(report.runs_failed == 3);
  const auto& s = report.summary;
  CHECK(s.at("errors").at("runs") == 3);
  REQUIRE(s.at("failed_runs").size() == 3);
  CHECK(s.at("failed_runs")[0].at("error") == "injected run failure");
  // The first group's three runs each logged one failed trial; the second group's runs stopped after one
  // trial (before trial 2), so only the first group counts trial errors.
  CHECK(s.at("errors").at("trials") == 3);
  const auto& groups = s.at("groups");
  REQUIRE(groups.size() == 2);
  CHECK(groups[0].at("name") == "touch.speed_m_per_s=0.05");
  CHECK(groups[0].at("errors") == 3);
  CHECK(groups[1].at("errors") == 0);
  CHECK(groups[1].at("trials") == 3);  // one whole trial per failed run is kept
  // A resume keeps the failed runs (a deterministic failure would only recur) and the same summary.
  const std::string before = readAll(dir.file("out/summary.json"));
  const auto again = run(exp, dir.file("out"), 2, true);
  CHECK(again.runs_executed == 0);
  CHECK(readAll(dir.file("out/summary.json")) == before);
}

TEST_CASE("a run that crashes fails alone and the batch goes on") {
  test_support::TempDir dir;
  const auto exp =
      batch_test::writeExperiment(dir, std::string(kResumeSweep) + R"(, "faults": {"crash_in_group": "touch.speed_m_per_s=0.05"})");
  const auto report = run(exp, dir.file("out"), 2);
  CHECK(report.runs_failed == 3);
  const auto& s = report.summary;
  REQUIRE(s.at("failed_runs").size() == 3);
#if defined(__SANITIZE_ADDRESS__)
  // AddressSanitizer catches the child's SIGSEGV, reports it and exits with status 1 instead.
  CHECK_THAT(s.at("failed_runs")[0].at("error").get<std::string>(), Catch::Matchers::Contains("exited with status"));
#else
  CHECK_THAT(s.at("failed_runs")[0].at("error").get<std::string>(), Catch::Matchers::Contains("signal 11"));
#endif
  CHECK(s.at("groups")[0].at("trials") == 3);   // the crashing runs keep their first trial
  CHECK(s.at("groups")[1].at("trials") == 3 * 3);  // whole
  CHECK(s.at("groups")[1].at("contact_rate") == 1.0);
}
