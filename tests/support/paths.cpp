#include "support/paths.hpp"

namespace test_support {

const std::string& sourceDir() {
  static const std::string dir = SKILL_SOURCE_DIR;
  return dir;
}

const std::string& harnessExe() {
  static const std::string exe = SKILL_HARNESS_EXE;
  return exe;
}

}  // namespace test_support
