// The CLI contract (docs/architecture.md): every subcommand exists, documents itself, bad input exits 2 on one line.
#include <catch2/catch.hpp>

#include "support/run_command.hpp"
#include "support/temp_dir.hpp"

using Catch::Matchers::Contains;
using test_support::runHarness;

namespace {

int lineCount(const std::string& text) {
  int lines = 0;
  for (char c : text) lines += c == '\n';
  return lines;
}

}  // namespace

TEST_CASE("every subcommand of the CLI contract is registered with help") {
  const char* commands[] = {"run", "fit", "rollout", "probe", "table", "compare", "plot", "tree", "merge", "validate"};
  const auto top = runHarness("--help");
  CHECK(top.exit_code == 0);
  for (const char* cmd : commands) {
    INFO(cmd);
    CHECK_THAT(top.output, Contains(cmd));
    const auto help = runHarness(std::string(cmd) + " --help");
    CHECK(help.exit_code == 0);
    CHECK_THAT(help.output, Contains("Usage"));
  }
}

TEST_CASE("contract options appear in each subcommand's help") {
  const std::pair<const char*, const char*> options[] = {
      {"run", "--out"},       {"run", "--jobs"},     {"run", "--seeds"},   {"run", "--set"},
      {"run", "--resume"},    {"run", "--shard"},    {"fit", "--variant"}, {"fit", "--basis"},
      {"fit", "--method"},    {"rollout", "--start"}, {"rollout", "--goal"}, {"rollout", "--scale"},
      {"rollout", "--tau"},   {"rollout", "--dt"},   {"probe", "--offset"}, {"table", "--paper"},
      {"tree", "--png"},      {"merge", "--out"}};
  for (const auto& [cmd, option] : options) {
    INFO(cmd << " " << option);
    CHECK_THAT(runHarness(std::string(cmd) + " --help").output, Contains(option));
  }
}

TEST_CASE("version prints the git description") {
  const auto r = runHarness("--version");
  CHECK(r.exit_code == 0);
  CHECK_THAT(r.output, Contains("harness "));
  CHECK(r.output.size() > std::string("harness \n").size());
}

TEST_CASE("flag errors exit 2 with one line") {
  for (const char* args : {"", "nosuchcommand", "fit --no-such-flag x.csv --out y.json",
                           "fit demo.csv --out s.json --variant wobbly", "run"}) {
    INFO(args);
    const auto r = runHarness(args);
    CHECK(r.exit_code == 2);
    CHECK(lineCount(r.output) == 1);
  }
}

TEST_CASE("validate rejects bad files with one line naming the file and exit 2") {
  test_support::TempDir dir;
  const std::pair<std::string, std::string> cases[] = {
      {dir.write("empty.json", ""), "empty"},
      {dir.write("cut.json", "{\"kind\": \"world\",\n \"x\": ["), "cut.json:2:"},
      {dir.write("nokind.json", "{\"a\": 1}"), "kind"},
      {dir.write("wrongtype.json", "{\"kind\": 3}"), "kind"},
      {dir.write("unknown.json", "{\"kind\": \"spaceship\"}"), "unknown kind"},
      {dir.write("array.json", "[1, 2]"), "object"},
      {dir.write("binary.json", std::string("{\0\0", 3)), "binary"},
      {dir.file("missing.json"), "not found"},
      {dir.path().string(), "directory"},
  };
  for (const auto& [path, expected] : cases) {
    INFO(path);
    const auto r = runHarness("validate '" + path + "'");
    CHECK(r.exit_code == 2);
    CHECK(lineCount(r.output) == 1);
    CHECK_THAT(r.output, Contains(path) && Contains(expected));
  }
}
