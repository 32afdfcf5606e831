// `harness table`: prints every checkpoint of every group, the paper's column on request, bad dirs exit 2.
#include <catch2/catch.hpp>

#include "result_fixture.hpp"
#include "support/run_command.hpp"

using Catch::Matchers::Contains;
using test_support::runHarness;

TEST_CASE("harness table prints the checkpoints and with paper the paper's Table II") {
  test_support::TempDir tmp;
  const auto dir = harness_test::writeResultDir(tmp, "a", 0);
  const auto plain = runHarness("table '" + dir + "'");
  CHECK(plain.exit_code == 0);
  for (const char* row : {"| 0 |", "| 5 |", "| 10 |", "| 20 |"}) CHECK_THAT(plain.output, Contains(row));
  CHECK_THAT(plain.output, Contains("bls"));
  CHECK(plain.output.find("11.70") == std::string::npos);
  const auto paper = runHarness("table '" + dir + "' --paper");
  CHECK(paper.exit_code == 0);
  CHECK_THAT(paper.output, Contains("11.70"));  // Table II at 0 insertions
  CHECK_THAT(paper.output, Contains("3.40"));   // and at 20
}

TEST_CASE("harness table on a directory without a summary is one line and exit 2") {
  test_support::TempDir tmp;
  const auto r = runHarness("table '" + tmp.path().string() + "'");
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.output, Contains("summary.json"));
  CHECK(std::count(r.output.begin(), r.output.end(), '\n') == 1);
}
