// `harness tree` and `harness validate` on tree files: ok trees pass, bad ones exit 2 with file:line on
// one line, --png writes a PNG, --trace colors the picture by status.
#include <catch2/catch.hpp>

#include <fstream>

#include "support/run_command.hpp"
#include "support/temp_dir.hpp"

using Catch::Matchers::Contains;
using test_support::runHarness;

namespace {

const char* kTree = R"(<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence name="steps">
      <Fallback><AlwaysFailure name="check"/><AlwaysSuccess name="fix"/></Fallback>
      <Parallel><AlwaysSuccess name="a"/><Inverter><AlwaysFailure name="b"/></Inverter></Parallel>
    </Sequence>
  </BehaviorTree>
</root>)";

}  // namespace

TEST_CASE("harness tree accepts a valid tree and writes a PNG") {
  test_support::TempDir dir;
  const std::string tree = dir.write("t.xml", kTree);
  const std::string png = dir.file("t.png");
  const auto r = runHarness("tree '" + tree + "' --png '" + png + "'");
  INFO(r.output);
  CHECK(r.exit_code == 0);
  CHECK_THAT(r.output, Contains("ok"));
  const std::string bytes = test_support::readAll(png);
  REQUIRE(bytes.size() > 8);
  CHECK(bytes.substr(1, 3) == "PNG");
  CHECK(runHarness("validate '" + tree + "'").exit_code == 0);
}

TEST_CASE("harness tree rejects a bad tree with file and line on one line") {
  test_support::TempDir dir;
  const std::string tree = dir.write("bad.xml", "<root BTCPP_format=\"4\">\n<BehaviorTree ID=\"Main\">\n"
                                                "<Sequence>\n<NoSuchNode/>\n</Sequence></BehaviorTree></root>");
  for (const std::string cmd : {"tree", "validate"}) {
    const auto r = runHarness(cmd + " '" + tree + "'");
    INFO(r.output);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.output, Contains(tree + ":4:"));
    CHECK_THAT(r.output, Contains("NoSuchNode"));
    int lines = 0;
    for (char c : r.output) lines += c == '\n';
    CHECK(lines == 1);
  }
}

TEST_CASE("harness tree colors nodes by the last status in a trace") {
  test_support::TempDir dir;
  const std::string tree = dir.write("t.xml", kTree);
  const std::string trace = dir.write(
      "trace.jsonl",
      "{\"event\":\"transition\",\"tick\":1,\"t_s\":0,\"uid\":2,\"node\":\"Main/steps/Fallback/check\","
      "\"from\":\"IDLE\",\"to\":\"FAILURE\"}\n"
      "{\"event\":\"counts\",\"uid\":2,\"node\":\"Main/steps/Fallback/check\",\"ticks\":3,\"successes\":0,"
      "\"failures\":3}\n");
  const std::string dot = dir.file("t.dot");
  const auto r = runHarness("tree '" + tree + "' --trace '" + trace + "' --dot '" + dot + "'");
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  const std::string text = test_support::readAll(dot);
  CHECK_THAT(text, Contains("fillcolor=\"#f28b82\", label=\"check\\nticks 3  S 0  F 3\""));
  CHECK_THAT(text, Contains("fillcolor=\"#eeeeee\", label=\"fix\""));  // not in the trace
  const std::string bad = dir.write("bad.jsonl", "not json\n");
  const auto b = runHarness("tree '" + tree + "' --trace '" + bad + "'");
  CHECK(b.exit_code == 2);
  CHECK_THAT(b.output, Contains(bad + ":1:"));
}

TEST_CASE("harness tree --main picks one of several trees; without it the error lists them") {
  test_support::TempDir dir;
  const std::string tree = dir.write("two.xml", "<root BTCPP_format=\"4\">\n<BehaviorTree ID=\"A\"><AlwaysSuccess/>"
                                                "</BehaviorTree>\n<BehaviorTree ID=\"B\"><Sequence><AlwaysSuccess/>"
                                                "<Script code=\"x := 1\"/></Sequence></BehaviorTree></root>");
  const auto none = runHarness("tree '" + tree + "'");
  INFO(none.output);
  CHECK(none.exit_code == 2);
  CHECK_THAT(none.output, Contains(tree + ":1:") && Contains("(A, B)") && Contains("--main"));
  const auto b = runHarness("tree '" + tree + "' --main B");
  INFO(b.output);
  CHECK(b.exit_code == 0);
  CHECK_THAT(b.output, Contains("ok (main tree B, 3 nodes)"));
  CHECK(runHarness("tree '" + tree + "' --main C").exit_code == 2);
}
