#pragma once
// Shared by the libFuzzer targets: what counts as a finding. Bad input must come back as
// common::InputError (the CLI's one-line exit 2) whose message is one line of valid UTF-8; any other
// exception escapes the target and libFuzzer reports it, like a sanitizer error, a timeout or running out
// of memory. Accepted input must give finite results (check()).
#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>

#include "common/input_error.hpp"

namespace fuzz {

inline std::string text(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

/// A finding that is no crash by itself: printed, then the process aborts (libFuzzer keeps the input).
[[noreturn]] inline void fail(const std::string& what) {
  std::fprintf(stderr, "fuzz finding: %s\n", what.c_str());
  __builtin_trap();
}

inline void check(bool ok, const char* what) {
  if (!ok) fail(what);
}

inline bool allFinite(const Eigen::MatrixXd& m) { return m.allFinite(); }

/// Runs `fn`; returns true if it finished, false if it threw an InputError (the expected answer to bad
/// input). Anything else propagates.
template <class Fn>
bool acceptsOrRejects(Fn&& fn) {
  try {
    fn();
    return true;
  } catch (const common::InputError& e) {
    const std::string what = e.what();
    if (what.find('\n') != std::string::npos || !common::isValidUtf8(what))
      fail("InputError message is not one line of valid UTF-8: " + what);
    return false;
  }
}

}  // namespace fuzz
