// One writer per result directory, and a failed command leaves no result directory behind.
#include <fcntl.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <sstream>

#include "common/dir_lock.hpp"
#include "workspace.hpp"
#include "support/paths.hpp"

using Catch::Matchers::Contains;
using robustness::kTinyRun;
using robustness::Workspace;

namespace {

// The number of trial records in the logs of a result directory, from its summary.
long long trialsInSummary(const std::string& dir) {
  const common::Json s = common::readJsonFile(dir + "/summary.json");
  long long n = 0;
  for (const auto& g : s.at("groups")) n += g.at("trials").get<long long>();
  return n;
}

}  // namespace

TEST_CASE("a second writer of a result directory is refused with the holder's pid") {
  Workspace ws;
  ws.jsonCopy("experiments/peg_ring.json", "exp.json");
  {
    const common::DirLock held = common::DirLock::acquire(ws.file("o"));
    const std::string pid = "(pid " + std::to_string(::getpid()) + ")";
    ws.expectRefused("run exp.json --out o " + std::string(kTinyRun), "o: in use by another harness process " + pid);
    ws.expectRefused("run exp.json --out o --resume " + std::string(kTinyRun), pid);
  }
  CHECK_FALSE(robustness::fs::exists(ws.file("o/.lock")));  // released: the holder removes its lock file
}

// A batch killed with -9 while it forks a run child: the child still has the lock's descriptor for a moment
// (it closes it first thing) while the file names the dead batch. --resume right after the kill waited for
// nothing and was refused, naming a dead pid (seen in "kill -9 at any moment then resume").
TEST_CASE("a lock left to a dying child of a dead holder is waited for but a live holder is refused at once") {
  Workspace ws;
  const std::string dir = ws.file("o");
  robustness::fs::create_directories(dir);
  const pid_t dead = ::fork();  // a pid that is certainly gone once reaped
  if (dead == 0) ::_exit(0);
  ::waitpid(dead, nullptr, 0);
  int ready[2];
  REQUIRE(::pipe(ready) == 0);
  const pid_t holder = ::fork();
  REQUIRE(holder >= 0);
  if (holder == 0) {  // holds the lock 300 ms under the dead pid's name
    const int fd = ::open((dir + "/.lock").c_str(), O_RDWR | O_CREAT, 0644);
    const std::string pid = std::to_string(dead) + "\n";
    if (fd < 0 || ::flock(fd, LOCK_EX) != 0 || ::write(fd, pid.data(), pid.size()) < 0) ::_exit(1);
    if (::write(ready[1], "x", 1) != 1) ::_exit(1);
    ::usleep(300000);
    ::_exit(0);
  }
  char byte = 0;
  REQUIRE(::read(ready[0], &byte, 1) == 1);
  CHECK_NOTHROW(common::DirLock::acquire(dir));
  ::waitpid(holder, nullptr, 0);
  // The holder alive and named: refused at once, not after a wait.
  const common::DirLock held = common::DirLock::acquire(dir);
  const pid_t second = ::fork();
  if (second == 0) {
    const auto t0 = std::chrono::steady_clock::now();
    try {
      common::DirLock::acquire(dir);
    } catch (const common::InputError&) {
      ::_exit(std::chrono::steady_clock::now() - t0 < std::chrono::milliseconds(500) ? 0 : 2);
    }
    ::_exit(1);
  }
  int status = -1;
  ::waitpid(second, &status, 0);
  CHECK(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 0);
  ::close(ready[0]);
  ::close(ready[1]);
}

TEST_CASE("an unrelated folder is not written into") {
  Workspace ws;
  ws.jsonCopy("experiments/peg_ring.json", "exp.json");
  ws.write("mine/notes.txt", "my notes\n");
  ws.expectRefused("run exp.json --out mine " + std::string(kTinyRun), "mine: is not empty and holds no batch (found 'notes.txt')");
  CHECK(test_support::readAll(ws.file("mine/notes.txt")) == "my notes\n");
}

TEST_CASE("a run that fails validation leaves no folder, so the corrected command just works") {
  Workspace ws;
  ws.jsonCopy("experiments/peg_ring.json", "exp.json");
  ws.expectRefused("run exp.json --out new/deep/o --set policy.type=wobbly " + std::string(kTinyRun), "policy.type");
  ws.expectRefused("run exp.json --out o --seeds 9..1 " + std::string(kTinyRun), "seeds");
  const auto r = ws.harness("run exp.json --out new/deep/o " + std::string(kTinyRun));
  INFO(r.output);
  CHECK(r.exit_code == 0);
  CHECK(trialsInSummary(ws.file("new/deep/o")) == 1);
}

TEST_CASE("a wiping batch that fails validation leaves nothing behind either") {
  Workspace ws;
  const std::string wiping = robustness::sh(robustness::shipped("experiments/wiping/nominal.json"));
  ws.expectRefused("run " + wiping + " --out w --seeds 1..1 --quiet --set world.tool.type=peg", "tabletop.json: key 'tool.size_m'");
  ws.expectRefused("run " + wiping + " --out w --seeds 1..1 --quiet --set no_such_key=1", "no_such_key");
}

TEST_CASE("two runs started at once on one folder: one runs, the other is refused cleanly (20 times)") {
  Workspace ws;
  ws.jsonCopy("experiments/peg_ring.json", "exp.json");
  int lock_refusals = 0;
  for (int i = 0; i < 20; ++i) {
    const std::string out = "o" + std::to_string(i);
    const std::string run = robustness::sh(test_support::harnessExe()) + " run exp.json --jobs 1 --out " + out + " " + kTinyRun;
    const auto r = test_support::runCommand(
        "cd " + robustness::sh(ws.path().string()) + "; " + run + " >a.log 2>&1 & a=$!; " + run +
        " >b.log 2>&1 & b=$!; wait $a; ra=$?; wait $b; rb=$?; echo $a $ra $b $rb");
    std::istringstream fields(r.output);
    long pid_a = 0, pid_b = 0;
    int rc_a = -1, rc_b = -1;
    fields >> pid_a >> rc_a >> pid_b >> rc_b;
    INFO("round " << i << ": " << r.output);
    REQUIRE(((rc_a == 0 && rc_b == 2) || (rc_a == 2 && rc_b == 0)));
    const long winner = rc_a == 0 ? pid_a : pid_b;
    const std::string refusal = test_support::readAll(ws.file(rc_a == 0 ? "b.log" : "a.log"));
    INFO(refusal);
    CHECK(std::count(refusal.begin(), refusal.end(), '\n') == 1);
    const bool locked = refusal.find("in use by another harness process") != std::string::npos;
    // The later one may also come after the first has finished: then the folder holds a batch.
    CHECK((locked || refusal.find("already holds a batch") != std::string::npos));
    if (locked) {
      ++lock_refusals;
      CHECK_THAT(refusal, Contains("(pid " + std::to_string(winner) + ")"));
    }
    CHECK(trialsInSummary(ws.file(out)) == 1);
    // Two --resume at once on the finished batch: the later one is refused by the lock or re-reports the batch;
    // neither adds trials.
    const auto resumed = test_support::runCommand("cd " + robustness::sh(ws.path().string()) + "; " + run +
                                                  " --resume >c.log 2>&1 & c=$!; " + run +
                                                  " --resume >d.log 2>&1 & d=$!; wait $c; rc=$?; wait $d; rd=$?; echo $rc $rd");
    INFO("resume round " << i << ": " << resumed.output);
    CHECK((resumed.output == "0 0\n" || resumed.output == "0 2\n" || resumed.output == "2 0\n"));
    CHECK(trialsInSummary(ws.file(out)) == 1);
  }
  WARN(lock_refusals << " of 20 refusals by the lock, the others by the finished batch");
}
