// Wiping through the same batch runner as peg-ring: `harness run` of a wiping experiment with --jobs 2 over ten
// seeds (ten part layouts), killed with SIGKILL and resumed, and split into shards and merged, gives the bytes
// of an uninterrupted run. The runs are cut to 4 s of simulated time to keep the test short; the machinery is
// the same for a full run.
#include <catch2/catch.hpp>

#include <signal.h>

#include <chrono>
#include <filesystem>
#include <map>
#include <thread>

#include "common/json_file.hpp"
#include "support/run_command.hpp"
#include "support/temp_dir.hpp"
#include "support/paths.hpp"

namespace fs = std::filesystem;
using test_support::readAll;

namespace {

std::vector<std::string> wipingRunArgs(const std::string& out, const std::vector<std::string>& more = {}) {
  std::vector<std::string> a{test_support::harnessExe(), "run", test_support::sourceDir() + "/experiments/wiping/nominal.json",
                             "--out", out, "--seeds", "1..10", "--jobs", "2", "--quiet", "--set", "max_sim_time_s=4"};
  a.insert(a.end(), more.begin(), more.end());
  return a;
}

// Every file but timing.json (wall times) and plots.
std::map<std::string, std::string> resultFiles(const std::string& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    const std::string name = fs::relative(e.path(), dir).string();
    if (e.is_regular_file() && name != "timing.json" && name != "batch.json") files[name] = readAll(e.path().string());
  }
  return files;
}

std::size_t logsIn(const std::string& runs) {
  std::size_t n = 0;
  if (fs::is_directory(runs))
    for (const auto& e : fs::directory_iterator(runs)) n += e.path().extension() == ".jsonl" ? 1 : 0;
  return n;
}

}  // namespace

TEST_CASE("a wiping batch resumed after SIGKILL and merged from shards equals an uninterrupted run") {
  test_support::TempDir dir;
  const std::string ref = dir.file("reference"), killed = dir.file("killed");
  REQUIRE(test_support::waitExit(test_support::spawn(wipingRunArgs(ref))) == 0);
  const auto reference = resultFiles(ref);
  CHECK(logsIn(ref + "/runs") == 10);
  const auto summary = common::readJsonFile(ref + "/summary.json");
  REQUIRE(summary.at("groups").size() == 1);
  CHECK(summary.at("groups")[0].at("runs_count") == 10);
  CHECK(summary.at("errors").at("runs") == 0);

  // Killed once a few runs are done and others are under way.
  const pid_t child = test_support::spawn(wipingRunArgs(killed));
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (logsIn(killed + "/runs") < 3 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  ::kill(child, SIGKILL);
  CHECK(test_support::waitExit(child) == -SIGKILL);
  CHECK_FALSE(fs::exists(killed + "/summary.json"));
  CHECK(logsIn(killed + "/runs") < 10);
  REQUIRE(test_support::waitExit(test_support::spawn(wipingRunArgs(killed, {"--resume"}))) == 0);
  CHECK(resultFiles(killed) == reference);

  // Three shards, one of them run with a single job, merged.
  std::vector<std::string> shards;
  for (int k = 1; k <= 3; ++k) {
    shards.push_back(dir.file("shard" + std::to_string(k)));
    auto args = wipingRunArgs(shards.back(), {"--shard", std::to_string(k) + "/3"});
    if (k == 2) args[8] = "1";  // --jobs 1
    REQUIRE(test_support::waitExit(test_support::spawn(args)) == 0);
  }
  const auto merge = test_support::runHarness("merge '" + shards[0] + "' '" + shards[1] + "' '" + shards[2] +
                                              "' --out '" + dir.file("merged") + "'");
  REQUIRE(merge.exit_code == 0);
  CHECK(resultFiles(dir.file("merged")) == reference);
}

TEST_CASE("a wiping run with a missing or wrong skill file exits 2 and leaves no result folder") {
  test_support::TempDir dir;
  const std::string exp = test_support::sourceDir() + "/experiments/wiping/nominal.json";
  for (const std::string& set : {std::string("skills.skill3_stroke=nowhere.json"),
                                 std::string("tree=../../worlds/tabletop.json"), std::string("world.dt_s=-1")}) {
    INFO(set);
    const auto r = test_support::runHarness("run '" + exp + "' --quiet --out '" + dir.file("out") + "' --set '" + set + "'");
    CHECK(r.exit_code == 2);
    CHECK(std::count(r.output.begin(), r.output.end(), '\n') == 1);
    CHECK_FALSE(fs::exists(dir.file("out")));
  }
}
