#include "harness/batch/isolated_run.hpp"

#include <signal.h>
#include <fcntl.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <mutex>
#include <shared_mutex>
#include <stdexcept>
#include <string>

#include "common/input_error.hpp"

namespace harness::batch {
namespace {

std::shared_mutex& forkGate() {
  static std::shared_mutex gate;
  return gate;
}
thread_local bool t_holds_activity = false;

// This thread's shared hold on the gate, let go of for the scope (none to let go of: nothing happens).
class ActivityReleased {
 public:
  ActivityReleased() : held_(t_holds_activity) {
    if (held_) forkGate().unlock_shared();
  }
  ~ActivityReleased() {
    if (held_) forkGate().lock_shared();
  }
  ActivityReleased(const ActivityReleased&) = delete;
  ActivityReleased& operator=(const ActivityReleased&) = delete;

 private:
  bool held_;
};

void writeAll(int fd, const std::string& bytes) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return;  // the parent is gone; nothing left to tell
    done += static_cast<std::size_t>(n);
  }
}

[[noreturn]] void childMain(const RunFunction& run_one, const RunContext& ctx, int fd, pid_t parent) {
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (::getppid() != parent) ::_exit(1);  // the parent died before prctl took effect
  RunContext child{ctx.group, ctx.run, ctx.log_path,
                   [fd](const tasks::peg_ring::TrialRecord& t) { writeAll(fd, t.error.empty() ? "t" : "e"); }};
  int code = 0;
  try {
    run_one(child);
  } catch (const common::InputError& e) {
    writeAll(fd, std::string("I") + e.what());
    code = 2;
  } catch (const std::exception& e) {
    writeAll(fd, std::string("X") + e.what());
    code = 1;
  } catch (...) {
    writeAll(fd, "Xunknown exception");
    code = 1;
  }
  ::close(fd);
  ::_exit(code);  // no atexit handlers, no static destructors: they belong to the parent
}

}  // namespace

ParentActivity::ParentActivity() {
  if (t_holds_activity) throw std::logic_error("ParentActivity: already held by this thread");
  forkGate().lock_shared();
  t_holds_activity = true;
}

ParentActivity::~ParentActivity() {
  t_holds_activity = false;
  forkGate().unlock_shared();
}

void runIsolated(const RunFunction& run_one, const RunContext& ctx) {
  int fds[2];
  const pid_t parent = ::getpid();
  pid_t pid = -1;
  {
    // Exclusive: no other worker runs parent code (see ParentActivity). It also closes the parent's
    // write end before another worker forks, whose child would otherwise inherit it and hold this pipe
    // open (no EOF here until that other run ends).
    const ActivityReleased released;
    const std::unique_lock<std::shared_mutex> exclusive(forkGate());
    if (::pipe2(fds, O_CLOEXEC) != 0) throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
    pid = ::fork();
    if (pid < 0) {
      ::close(fds[0]);
      ::close(fds[1]);
      throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
    }
    if (pid == 0) {
      ::close(fds[0]);
      childMain(run_one, ctx, fds[1], parent);
    }
    ::close(fds[1]);
  }
  std::string outcome;
  char buf[4096];
  bool in_outcome = false;
  for (;;) {
    ssize_t n = 0;
    {
      const ActivityReleased released;  // blocked on the child: another worker may fork meanwhile
      n = ::read(fds[0], buf, sizeof buf);
    }
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    for (ssize_t i = 0; i < n; ++i) {
      if (in_outcome) outcome += buf[i];
      else if (buf[i] == 't' || buf[i] == 'e') {
        tasks::peg_ring::TrialRecord report;  // progress needs only whether the trial had an error
        if (buf[i] == 'e') report.error = "error";
        ctx.trial_done(report);
      } else {
        in_outcome = true;
        outcome += buf[i];
      }
    }
  }
  ::close(fds[0]);
  int status = 0;
  {
    const ActivityReleased released;
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
  }
  if (!outcome.empty() && outcome[0] == 'I') throw common::InputError({}, outcome.substr(1));
  if (!outcome.empty()) throw std::runtime_error(outcome.substr(1));
  if (WIFSIGNALED(status)) {
    const int sig = WTERMSIG(status);
    const char* name = ::strsignal(sig);
    throw std::runtime_error("run crashed: signal " + std::to_string(sig) + " (" + (name ? name : "?") + ")");
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw std::runtime_error("run process exited with status " + std::to_string(WEXITSTATUS(status)));
}

}  // namespace harness::batch
