#pragma once
// Where the tests find the repository (worlds/, experiments/) and the harness binary. The paths are compiled
// into one file (paths.cpp), not into every test file: a test's object code then does not depend on where the
// tree is checked out, and ccache serves it to every clone and worktree.
#include <string>

namespace test_support {

/// The repository root.
const std::string& sourceDir();

/// The harness binary of this build tree.
const std::string& harnessExe();

/// A path under the repository root.
inline std::string sourcePath(const std::string& relative) { return sourceDir() + "/" + relative; }

}  // namespace test_support
