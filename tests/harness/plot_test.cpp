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
  for (const char* name : {"learning_curve.png", "per_seed.png", "initial_offsets.png", "attempt_paths.png"}) {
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

TEST_CASE("harness plot works in a directory whose name has a quote and a space, with plain-text legends") {
  // The paths go into a gnuplot script and a shell command: both need their own quoting.
  test_support::TempDir tmp;
  const auto dir = harness_test::writeResultDir(tmp, "it's a run", 0, 2, 12);
  const auto r = runHarness("plot \"" + dir + "\"");
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  CHECK(test_support::readAll(dir + "/plots/learning_curve.png").compare(0, 8, "\x89PNG\r\n\x1a\n") == 0);
  // gnuplot's enhanced text would render the underscore of bls_rr as a subscript.
  const std::string script = test_support::readAll(dir + "/plots/plots.gp");
  std::size_t terminals = 0, plain = 0;
  for (std::size_t at = script.find("set terminal"); at != std::string::npos; at = script.find("set terminal", at + 1)) {
    ++terminals;
    const std::string line = script.substr(at, script.find('\n', at) - at);
    if (line.find("noenhanced") != std::string::npos) ++plain;
  }
  CHECK(terminals == 4);  // learning curve, per seed, initial offsets, attempt paths
  CHECK(plain == terminals);
}
