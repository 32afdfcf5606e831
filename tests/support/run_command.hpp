#pragma once
// Runs a shell command in a test and captures its exit code and output. For CLI-level tests only.
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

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
  return runCommand(std::string("'") + SKILL_HARNESS_EXE + "' " + args);
}

}  // namespace test_support
