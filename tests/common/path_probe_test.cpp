#include "common/path_probe.hpp"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <string>

#include "common/input_error.hpp"
#include "support/temp_dir.hpp"

namespace fs = std::filesystem;

TEST_CASE("probePath names what is there and never throws for paths the OS refuses") {
  test_support::TempDir dir;
  const std::string file = dir.write("a.txt", "x");
  CHECK(common::probePath(file).kind == common::PathKind::regular_file);
  CHECK(common::probePath(dir.path().string()).kind == common::PathKind::directory);
  CHECK(common::probePath(dir.file("missing")).kind == common::PathKind::missing);
  // A file used as a folder is ENOTDIR: missing, as open(2) sees it.
  CHECK(common::probePath(file + "/below").kind == common::PathKind::missing);

  const std::string too_long = dir.file(std::string(300, 'n'));  // one segment over NAME_MAX (255)
  const common::PathProbe p = common::probePath(too_long);
  CHECK(p.kind == common::PathKind::unreadable);
  CHECK(p.reason == "file name too long");
  CHECK_FALSE(common::pathExists(too_long));
  CHECK_FALSE(common::isRegularFile(too_long));
  CHECK(common::whyNotAFile(p, "P") == "cannot be looked up (file name too long): P");
  CHECK(common::whyNotAFile(common::probePath(dir.path().string()), "D") == "is a directory, expected a file: D");
}

TEST_CASE("folder helpers answer for missing folders and refuse with the folder's name") {
  test_support::TempDir dir;
  CHECK(common::folderEntries(dir.file("none")).empty());
  CHECK_FALSE(common::folderHoldsEntries(dir.file("none")));
  CHECK_FALSE(common::folderHoldsEntries(dir.path().string()));
  dir.write("b.txt", "y");
  CHECK(common::folderHoldsEntries(dir.path().string()));
  REQUIRE(common::folderEntries(dir.path().string()).size() == 1);

  const std::string nested = dir.file("x/y/z");
  common::makeFolders(nested);
  CHECK(common::isDirectory(nested));
  // A folder below a file cannot be made: the error is one InputError naming the folder.
  const std::string under_file = dir.file("b.txt") + "/sub";
  try {
    common::makeFolders(under_file);
    FAIL("makeFolders below a file succeeded");
  } catch (const common::InputError& e) {
    CHECK(std::string(e.what()).find(under_file) != std::string::npos);
  }

  common::removeFileIfPresent(dir.file("b.txt"));
  CHECK_FALSE(common::pathExists(dir.file("b.txt")));
  CHECK_NOTHROW(common::removeFileIfPresent(dir.file("b.txt")));
}
