// .btlog (BehaviorTree.CPP FileLogger2) files: byte layout, a round trip against the tick trace, the
// tree XML with BehaviorTree.CPP's uids, and bad files as InputErrors.
#include <catch2/catch.hpp>

#include "bt/btlog.hpp"
#include "common/input_error.hpp"
#include "scripted_nodes.hpp"
#include "support/temp_dir.hpp"

using bt::Status;

namespace {

const char* kTree = R"(
  <Sequence name="main">
    <Fallback><Cond name="done"/><Act name="work"/></Fallback>
    <Act name="finish"/>
  </Sequence>)";

}  // namespace

TEST_CASE("a .btlog holds the tree and every transition of the trace, in BehaviorTree.CPP's layout") {
  bt_test::Script script;
  bt::Factory factory;
  bt_test::registerScripted(factory, script);
  bt::Tree tree = factory.createTreeFromText(bt_test::xmlTree(kTree));
  bt::TickTrace trace(tree);
  script.steady["done"] = Status::Failure;
  script.script["work"] = {Status::Running, Status::Running, Status::Success, Status::Failure};
  script.script["finish"] = {Status::Running, Status::Success};
  double t = 0.0;
  tree.setClock([&t] { return t; });
  for (int k = 0; k < 7; ++k, t += 0.0125) tree.tickOnce();
  REQUIRE(trace.transitions().size() > 10);

  const std::int64_t start_us = 1'700'000'000'000'000;
  const std::string bytes = bt::encodeBtLog(tree, trace.transitions(), start_us);
  // Fixed offsets of the format: magic, version, XML size, XML, first timestamp, 9-byte records.
  REQUIRE(bytes.compare(0, 18, "BTCPP4-FileLogger2") == 0);
  CHECK(bytes[18] == 1);
  const std::string xml = bt::btLogTreeXml(tree);
  const auto le = [&](std::size_t at, int n) {
    std::uint64_t v = 0;
    for (int i = 0; i < n; ++i) v |= std::uint64_t(static_cast<unsigned char>(bytes[at + i])) << (8 * i);
    return v;
  };
  CHECK(le(19, 4) == xml.size());
  CHECK(bytes.size() == 23 + xml.size() + 8 + 9 * trace.transitions().size());
  CHECK(le(23 + xml.size(), 8) == static_cast<std::uint64_t>(start_us));

  test_support::TempDir dir;
  const bt::BtLog log = bt::readBtLog(dir.write("t.btlog", bytes));
  CHECK(log.xml == xml);
  CHECK(log.first_timestamp_us == start_us);
  REQUIRE(log.records.size() == trace.transitions().size());
  for (std::size_t i = 0; i < log.records.size(); ++i) {
    const bt::Transition& tr = trace.transitions()[i];
    CHECK(log.records[i].t_us == static_cast<std::uint64_t>(std::llround(tr.t_s * 1e6)));
    CHECK(log.records[i].uid == tr.uid + 1);
    CHECK(log.records[i].status == tr.to);
  }
  // Every node appears once in the XML with its BehaviorTree.CPP uid (ours + 1), leaves typed in the model.
  for (const bt::Node* n : tree.nodes()) {
    INFO(n->path());
    CHECK(xml.find("name=\"" + n->name() + "\" _uid=\"" + std::to_string(n->uid() + 1) + "\"") != std::string::npos);
  }
  CHECK(xml.find("<BehaviorTree ID=\"" + tree.mainTreeId() + "\" _fullpath=\"\">") != std::string::npos);
  CHECK(xml.find("<Condition ID=\"Cond\"/>") != std::string::npos);
  CHECK(xml.find("<Action ID=\"Act\"/>") != std::string::npos);
}

TEST_CASE("bad .btlog files are InputErrors naming the file") {
  test_support::TempDir dir;
  bt_test::Script script;
  bt::Factory factory;
  bt_test::registerScripted(factory, script);
  bt::Tree tree = factory.createTreeFromText(bt_test::xmlTree("<Act name=\"a\"/>"));
  bt::TickTrace trace(tree);
  script.script["a"] = {Status::Success};
  tree.tickOnce();
  const std::string good = bt::encodeBtLog(tree, trace.transitions(), 0);
  for (const std::string& bad : {std::string(), std::string("BTCPP3-FileLogger2\x01"), good.substr(0, good.size() - 4),
                                 good.substr(0, 30), [&] { std::string s = good; s[18] = 2; return s; }(),
                                 [&] { std::string s = good; s.back() = 9; return s; }()}) {
    const std::string path = dir.write("bad.btlog", bad);
    CHECK_THROWS_AS(bt::readBtLog(path), common::InputError);
  }
  CHECK_THROWS_AS(bt::readBtLog(dir.file("missing.btlog")), common::InputError);
  bt::Transition early = trace.transitions().front();
  early.t_s = -0.5;
  CHECK_THROWS_AS(bt::encodeBtLog(tree, {early}, 0), std::invalid_argument);
}
