// `harness plot`: the three figures exist as PNG files; a non-result directory exits 2.
#include <catch2/catch.hpp>

#include "result_fixture.hpp"
#include "support/run_command.hpp"

using test_support::runHarness;

TEST_CASE("harness plot writes the learning curve the offsets scatter and the attempt paths as png") {
  test_support::TempDir tmp;
  const auto dir = harness_test::writeResultDir(tmp, "a", 0, 3, 12);
  const auto r = runHarness("plot '" + dir + "'");
  REQUIRE(r.exit_code == 0);
  for (const char* name : {"learning_curve.png", "initial_offsets.png", "attempt_paths.png"}) {
    INFO(name);
    const std::string png = test_support::readAll(dir + "/plots/" + name);
    REQUIRE(png.size() > 1000);
    CHECK(png.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0);
  }
}

TEST_CASE("harness plot on a directory without results exits 2") {
  test_support::TempDir tmp;
  CHECK(runHarness("plot '" + tmp.path().string() + "'").exit_code == 2);
}
