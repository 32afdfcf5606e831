#pragma once
// Runs a shell command in a test and captures its exit code and output. For CLI-level tests only.
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <string>
#include <vector>
#include "support/paths.hpp"

namespace test_support {

struct CommandResult {
  int exit_code = -1;
  std::string output;  ///< stdout and stderr interleaved
};

/// Runs `command` through /bin/sh with stderr merged into stdout.
inline CommandResult runCommand(const std::string& command) {
  CommandResult result;
  FILE* pipe = ::popen((command + " 2>&1").c_str(), "r");
  if (pipe == nullptr) return result;
  std::array<char, 4096> buffer{};
  std::size_t n = 0;
  while ((n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0) result.output.append(buffer.data(), n);
  const int status = ::pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

/// The harness binary under test, with arguments appended.
inline CommandResult runHarness(const std::string& args) {
  return runCommand(std::string("'") + test_support::harnessExe() + "' " + args);
}

/// Starts argv[0] with `args` (stdout to /dev/null) without waiting: for tests that kill it.
inline pid_t spawn(const std::vector<std::string>& args) {
  std::fflush(nullptr);  // or the child's freopen would flush our buffered output a second time
  const pid_t pid = ::fork();
  if (pid == 0) {
    std::vector<char*> argv;
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    if (!std::freopen("/dev/null", "w", stdout)) ::_exit(126);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  return pid;
}

/// Waits for `pid`: its exit status, or minus the signal that killed it.
inline int waitExit(pid_t pid) {
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
}

}  // namespace test_support
