// Where results cannot be written: a missing folder, a file in the way, a read-only or a full filesystem.
// Exit 2 on one line, and what was written before is intact.
#include <sys/mount.h>
#include <unistd.h>

#include "workspace.hpp"

using robustness::kDemo;
using robustness::kSkill;
using robustness::Workspace;

namespace {


// A small tmpfs mounted on `dir` for the test's lifetime (needs root: CI runs as root; elsewhere the
// cases that need it are skipped with a warning).
class Tmpfs {
 public:
  Tmpfs(const std::string& dir, const char* options) : dir_(dir) {
    robustness::fs::create_directories(dir);
    mounted_ = ::geteuid() == 0 && ::mount("tmpfs", dir.c_str(), "tmpfs", 0, options) == 0;
  }
  ~Tmpfs() {
    if (mounted_) ::umount2(dir_.c_str(), MNT_DETACH);
  }
  bool mounted() const { return mounted_; }
  void remountReadOnly() const {
    ::mount("tmpfs", dir_.c_str(), "tmpfs", MS_REMOUNT | MS_RDONLY, nullptr);
  }

 private:
  std::string dir_;
  bool mounted_ = false;
};

}  // namespace

TEST_CASE("an --out in a folder that does not exist") {
  Workspace ws;
  ws.expectRefused("fit " + kDemo + " --out no/such/s.json --method lwr", "no/such/s.json: cannot create the file: its folder does not exist");
  ws.expectRefused("rollout " + kSkill + " --out no/such/t.csv", "its folder does not exist");
}

TEST_CASE("an --out that is empty, or a file where a folder is needed") {
  Workspace ws;
  for (const char* cmd : {"fit x.csv --out ''", "rollout s.json --out ''", "run e.json --out ''", "merge a --out ''"})
    ws.expectRefused(cmd, "--out: expected a path");
  ws.write("taken", "a file\n");
  ws.jsonCopy("experiments/peg_ring.json", "exp.json");
  ws.expectRefused("run exp.json --out taken " + std::string(robustness::kTinyRun), "taken");
  CHECK(test_support::readAll(ws.file("taken")) == "a file\n");
  ws.expectRefused("run exp.json --out taken/sub " + std::string(robustness::kTinyRun), "not a directory");
  ws.write("adir/inside", "x");
  ws.expectRefused("fit " + kDemo + " --out adir --method lwr", "adir: cannot replace the file: is a directory");
}

TEST_CASE("a read-only filesystem") {
  Workspace ws;
  const Tmpfs ro(ws.file("ro"), "size=64k");
  if (!ro.mounted()) {
    WARN("not root: read-only filesystem cases skipped");
    return;
  }
  ws.write("ro/s.json", "old skill\n");
  ro.remountReadOnly();
  ws.expectRefused("fit " + kDemo + " --out ro/s.json --method lwr", "ro/s.json: cannot create the file: read-only file system");
  CHECK(test_support::readAll(ws.file("ro/s.json")) == "old skill\n");
  ws.jsonCopy("experiments/peg_ring.json", "exp.json");
  ws.expectRefused("run exp.json --out ro/result " + std::string(robustness::kTinyRun), "read-only file system");
}

TEST_CASE("a full disk says so and keeps what was written before") {
  Workspace ws;
  const Tmpfs full(ws.file("full"), "size=16k");
  if (!full.mounted()) {
    WARN("not root: full-disk cases skipped");
    return;
  }
  ws.write("full/t.csv", "old trajectory\n");
  ws.write("full/filler", std::string(12 * 1024, 'x'));
  ws.expectRefused("rollout " + kSkill + " --out full/t.csv", "full/t.csv: write failed: no space left on device");
  CHECK(test_support::readAll(ws.file("full/t.csv")) == "old trajectory\n");
}
