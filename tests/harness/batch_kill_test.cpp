// The real thing: `harness run` of the peg-ring task killed with SIGKILL mid-way, then `--resume`, must
// leave the summary.json and run logs of an uninterrupted run, byte for byte.
#include <catch2/catch.hpp>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <thread>

#include "support/run_command.hpp"
#include "support/temp_dir.hpp"
#include "support/paths.hpp"

namespace fs = std::filesystem;
using test_support::readAll;
using test_support::spawn;
using test_support::waitExit;

namespace {

// Small and quick: spiral search (no model), two seeds, two insertions each.
std::vector<std::string> killRunArgs(const std::string& out) {
  return {test_support::harnessExe(), "run", test_support::sourceDir() + "/experiments/peg_ring.json", "--out", out,
          "--seeds", "1..2", "--jobs", "2", "--quiet", "--set", "trials.insertions=2", "--set",
          "table.checkpoints=[0,1]", "--set", "table.window=1", "--set", "policy.type=spiral"};
}

long long trialLines(const std::string& runs_dir) {
  long long n = 0;
  if (!fs::is_directory(runs_dir)) return 0;
  for (const auto& e : fs::directory_iterator(runs_dir)) {
    const std::string text = readAll(e.path().string());
    n += std::count(text.begin(), text.end(), '\n') - 1;
  }
  return n;
}

}  // namespace

TEST_CASE("harness run killed with SIGKILL then resumed equals an uninterrupted run") {
  test_support::TempDir dir;
  const std::string ref = dir.file("reference"), killed = dir.file("killed");
  REQUIRE(waitExit(spawn(killRunArgs(ref))) == 0);
  // Kill once at least one trial is logged but the batch is not finished (4 trials in all).
  const pid_t child = spawn(killRunArgs(killed));
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (trialLines(killed + "/runs") < 1 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  ::kill(child, SIGKILL);
  CHECK(waitExit(child) == -SIGKILL);
  CHECK_FALSE(fs::exists(killed + "/summary.json"));
  // A plain run refuses the used directory; --resume finishes it.
  CHECK(test_support::runCommand("'" + test_support::harnessExe() + "' run '" + test_support::sourceDir() +
                                 "/experiments/peg_ring.json' --out '" + killed + "' --quiet")
            .exit_code == 2);
  auto resume = killRunArgs(killed);
  resume.push_back("--resume");
  REQUIRE(waitExit(spawn(resume)) == 0);
  CHECK(readAll(killed + "/summary.json") == readAll(ref + "/summary.json"));
  for (const auto& e : fs::directory_iterator(ref + "/runs")) {
    INFO(e.path().filename());
    CHECK(readAll(killed + "/runs/" + e.path().filename().string()) == readAll(e.path().string()));
  }
}
