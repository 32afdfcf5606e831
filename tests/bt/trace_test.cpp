// The tick trace: transitions are consistent with the node states, counts match, files round-trip.
#include <catch2/catch.hpp>

#include <fstream>
#include <map>

#include "common/input_error.hpp"
#include "scripted_nodes.hpp"
#include "support/temp_dir.hpp"

using bt::Status;

namespace {

const char* kTree = R"(
  <ReactiveSequence>
    <Fallback><Cond name="done"/><Act name="work"/></Fallback>
    <Timeout msec="30"><Act name="wait"/></Timeout>
  </ReactiveSequence>)";

}  // namespace

TEST_CASE("Trace transitions chain per node and end in the node's status") {
  bt_test::Script script;
  bt::Factory factory;
  bt_test::registerScripted(factory, script);
  bt::Tree tree = factory.createTreeFromText(bt_test::xmlTree(kTree));
  bt::TickTrace trace(tree);
  script.steady["done"] = Status::Failure;
  script.script["work"] = {Status::Running, Status::Success, Status::Running, Status::Failure};
  double t = 0.0;
  tree.setClock([&t] { return t; });
  for (int k = 0; k < 8; ++k, t += 0.01) tree.tickOnce();

  std::map<int, Status> state;  // replay from Idle
  std::uint64_t last_tick = 0;
  for (const bt::Transition& tr : trace.transitions()) {
    CHECK(tr.from != tr.to);
    CHECK(tr.from == state[tr.uid]);
    CHECK(tr.tick >= last_tick);
    CHECK(tr.t_s == Approx(0.01 * static_cast<double>(tr.tick - 1)));
    state[tr.uid] = tr.to;
    last_tick = tr.tick;
  }
  for (const bt::Node* node : tree.nodes()) CHECK(state[node->uid()] == node->status());
  // Every success and failure a node returned is one transition into that status: parents reset them.
  for (const bt::Node* node : tree.nodes()) {
    std::uint64_t to_s = 0, to_f = 0;
    for (const bt::Transition& tr : trace.transitions()) {
      if (tr.uid != node->uid()) continue;
      to_s += tr.to == Status::Success;
      to_f += tr.to == Status::Failure;
    }
    INFO(node->path());
    CHECK(node->counts().successes == to_s);
    CHECK(node->counts().failures == to_f);
  }
}

TEST_CASE("Trace files round-trip to per-node statistics") {
  bt_test::Script script;
  bt::Factory factory;
  bt_test::registerScripted(factory, script);
  bt::Tree tree = factory.createTreeFromText(bt_test::xmlTree(kTree));
  bt::TickTrace trace(tree);
  script.steady["done"] = Status::Failure;
  script.steady["work"] = Status::Success;
  for (int k = 0; k < 5; ++k) tree.tickOnce();

  test_support::TempDir dir;
  const std::string path = dir.file("trace.jsonl");
  {
    std::ofstream out(path);
    trace.writeJsonLines(out);
  }
  const auto stats = bt::readTraceSummary(path);
  for (const bt::Node* node : tree.nodes()) {
    INFO(node->path());
    REQUIRE(stats.count(node->path()) == 1);
    const auto& s = stats.at(node->path());
    CHECK(s.counts.ticks == node->counts().ticks);
    CHECK(s.counts.successes == node->counts().successes);
    CHECK(s.counts.failures == node->counts().failures);
  }
  CHECK(stats.at("Main/ReactiveSequence/Fallback/work").last == Status::Success);
  CHECK(stats.at("Main/ReactiveSequence/Timeout/wait").last == Status::Running);

  const std::string bad = dir.write("bad.jsonl", "{\"event\":\"counts\",\"node\":\"a\",\"ticks\":1,\"successes\":0,"
                                                 "\"failures\":0}\n{\"event\":\"transition\",\"node\":\"a\"}\n");
  try {
    bt::readTraceSummary(bad);
    FAIL("no error");
  } catch (const common::InputError& e) {
    CHECK(e.where().line == 2);
  }
}

TEST_CASE("DOT output uses the Table I symbols and shapes") {
  bt_test::Script script;
  bt::Factory factory;
  bt_test::registerScripted(factory, script);
  bt::Tree tree = factory.createTreeFromText(bt_test::xmlTree(
      R"(<Sequence><Fallback><Cond name="c"/><Act name="a"/></Fallback><Parallel><Act name="p"/></Parallel></Sequence>)"));
  const std::string dot = bt::toDot(tree);
  CHECK_THAT(dot, Catch::Contains("label=\"→\""));
  CHECK_THAT(dot, Catch::Contains("label=\"?\""));
  CHECK_THAT(dot, Catch::Contains("label=\"⇉\""));
  CHECK_THAT(dot, Catch::Contains("shape=ellipse, style=filled, fillcolor=\"#ffffff\", label=\"c\""));
  CHECK_THAT(dot, Catch::Contains("shape=box, style=filled, fillcolor=\"#ffffff\", label=\"a\""));
}
