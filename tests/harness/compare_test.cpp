// `harness compare`: a uniform shift of every attempt count shows as that difference with a zero-width interval.
#include <catch2/catch.hpp>

#include "result_fixture.hpp"
#include "support/run_command.hpp"

using Catch::Matchers::Contains;
using test_support::runHarness;

TEST_CASE("harness compare reports the difference of two results with its interval") {
  test_support::TempDir tmp;
  const auto a = harness_test::writeResultDir(tmp, "a", 0);
  const auto b = harness_test::writeResultDir(tmp, "b", 2);  // same seeds, two more attempts everywhere
  const auto r = runHarness("compare '" + a + "' '" + b + "'");
  REQUIRE(r.exit_code == 0);
  // Same per-seed values shifted by 2: Welch's interval is centred on +2.00 (the spread is the seeds').
  CHECK_THAT(r.output, Contains("+2.00 ["));
  CHECK_THAT(r.output, Contains("]*"));  // and excludes zero
  const auto same = runHarness("compare '" + a + "' '" + a + "'");
  CHECK_THAT(same.output, Contains("+0.00 ["));
  CHECK(same.output.find("]*") == std::string::npos);
}

TEST_CASE("harness compare needs two result directories") {
  test_support::TempDir tmp;
  const auto a = harness_test::writeResultDir(tmp, "a", 0);
  CHECK(runHarness("compare '" + a + "'").exit_code == 2);
  CHECK(runHarness("compare '" + a + "' '" + tmp.path().string() + "/missing'").exit_code == 2);
}

TEST_CASE("harness compare --against compares every column with one group of the first directory") {
  test_support::TempDir tmp;
  const auto a = harness_test::writeResultDir(tmp, "a", 0);
  const auto b = harness_test::writeResultDir(tmp, "b", 2);
  // One directory: its own group against itself (zero), in the second: +2.
  const auto self = runHarness("compare --against bls '" + a + "'");
  REQUIRE(self.exit_code == 0);
  CHECK_THAT(self.output, Contains("+0.00 ["));
  const auto r = runHarness("compare --against bls '" + a + "' '" + b + "'");
  REQUIRE(r.exit_code == 0);
  CHECK_THAT(r.output, Contains("+2.00 ["));
  CHECK_THAT(r.output, Contains(a + " [bls]:bls"));
  CHECK(runHarness("compare --against nope '" + a + "'").exit_code == 2);
}
