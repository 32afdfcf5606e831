// Ports: typed literals, {key} references, type checks at creation, SubTree remapping.
#include <catch2/catch.hpp>

#include "common/input_error.hpp"
#include "common/random.hpp"
#include "scripted_nodes.hpp"

using bt::Status;

namespace {

/// Reads every supported type from ports and stores what it read on the blackboard under "seen_*".
class Reader final : public bt::SyncActionNode {
 public:
  Reader(const std::string& name, const bt::NodeConfig& config) : bt::SyncActionNode(name, config) {}
  static bt::PortsList providedPorts() {
    return {bt::InputPort<double>("d", 0.25, "a double"), bt::InputPort<int>("i", 7, "an int"),
            bt::InputPort<bool>("b", false, "a bool"), bt::InputPort<std::string>("s", std::string("none"), "text"),
            bt::InputPort<Eigen::Vector2d>("v2", Eigen::Vector2d(0, 0), "2-vector"),
            bt::InputPort<Eigen::Vector3d>("v3", Eigen::Vector3d(0, 0, 0), "3-vector")};
  }

 private:
  bt::Status onTick() override {
    auto& bb = blackboard();
    bb.set("seen_d", getInput<double>("d"));
    bb.set("seen_i", getInput<int>("i"));
    bb.set("seen_b", getInput<bool>("b"));
    bb.set("seen_s", getInput<std::string>("s"));
    bb.set("seen_v2", getInput<Eigen::Vector2d>("v2"));
    bb.set("seen_v3", getInput<Eigen::Vector3d>("v3"));
    return bt::Status::Success;
  }
};

class Writer final : public bt::SyncActionNode {
 public:
  Writer(const std::string& name, const bt::NodeConfig& config) : bt::SyncActionNode(name, config) {}
  static bt::PortsList providedPorts() {
    return {bt::InputPort<Eigen::Vector3d>("value"), bt::OutputPort<Eigen::Vector3d>("out", "{goal}", "where")};
  }

 private:
  bt::Status onTick() override {
    setOutput("out", getInput<Eigen::Vector3d>("value"));
    return bt::Status::Success;
  }
};

class IntWriter final : public bt::SyncActionNode {
 public:
  IntWriter(const std::string& name, const bt::NodeConfig& config) : bt::SyncActionNode(name, config) {}
  static bt::PortsList providedPorts() { return {bt::OutputPort<int>("out")}; }

 private:
  bt::Status onTick() override {
    setOutput("out", 42);
    return bt::Status::Success;
  }
};

bt::Factory makeFactory() {
  bt::Factory f;
  f.registerNodeType<Reader>("Reader");
  f.registerNodeType<Writer>("Writer");
  f.registerNodeType<IntWriter>("IntWriter");
  return f;
}

std::string print17(double v) { return bt::Convert<double>::print(v); }

}  // namespace

TEST_CASE("Literal ports convert double int bool string and Eigen vectors exactly") {
  const bt::Factory factory = makeFactory();
  common::Random rng(7);
  for (int trial = 0; trial < 50; ++trial) {
    const double d = rng.uniform(-1e3, 1e3);
    const int i = static_cast<int>(rng.uniformInt(-100000, 100000));
    const bool b = trial % 2 == 0;
    const Eigen::Vector2d v2(rng.uniform(-1e3, 1e3), rng.uniform(-1e3, 1e3));
    const Eigen::Vector3d v3(rng.uniform(-1e3, 1e3), rng.uniform(-1e3, 1e3), rng.uniform(-1e3, 1e3));
    const std::string xml = bt_test::xmlTree("<Reader d=\"" + print17(d) + "\" i=\"" + std::to_string(i) + "\" b=\"" +
                                             (b ? "true" : "false") + "\" s=\"peg ring\" v2=\"" + print17(v2.x()) +
                                             ";" + print17(v2.y()) + "\" v3=\"" + print17(v3.x()) + ";" +
                                             print17(v3.y()) + ";" + print17(v3.z()) + "\"/>");
    bt::Tree tree = factory.createTreeFromText(xml);
    REQUIRE(tree.tickOnce() == Status::Success);
    const auto& bb = tree.blackboard();
    CHECK(bb.get<double>("seen_d") == d);
    CHECK(bb.get<int>("seen_i") == i);
    CHECK(bb.get<bool>("seen_b") == b);
    CHECK(bb.get<std::string>("seen_s") == "peg ring");
    CHECK(bb.get<Eigen::Vector2d>("seen_v2") == v2);
    CHECK(bb.get<Eigen::Vector3d>("seen_v3") == v3);
  }
}

TEST_CASE("Omitted ports take their declared defaults") {
  const bt::Factory factory = makeFactory();
  bt::Tree tree = factory.createTreeFromText(bt_test::xmlTree("<Reader/>"));
  REQUIRE(tree.tickOnce() == Status::Success);
  CHECK(tree.blackboard().get<double>("seen_d") == 0.25);
  CHECK(tree.blackboard().get<int>("seen_i") == 7);
  CHECK(tree.blackboard().get<std::string>("seen_s") == "none");
}

TEST_CASE("Bad literals are errors at creation with the line") {
  const bt::Factory factory = makeFactory();
  for (const char* attr : {"d=\"1.5x\"", "d=\"nan\"", "i=\"2.5\"", "i=\"\"", "b=\"yes\"", "v2=\"1;2;3\"", "v3=\"1;2\"",
                           "v3=\"1;;3\"", "v3=\"1;2;3;\""}) {
    INFO(attr);
    try {
      factory.createTreeFromText(bt_test::xmlTree(std::string("\n<Reader ") + attr + "/>"), "r.xml");
      FAIL("no error");
    } catch (const common::InputError& e) {
      CHECK(e.where().line == 2);
      CHECK_THAT(e.what(), Catch::Contains("is not a"));
    }
  }
}

TEST_CASE("Blackboard references connect an output to an input of the same type") {
  const bt::Factory factory = makeFactory();
  bt::Tree tree = factory.createTreeFromText(bt_test::xmlTree(R"(
    <Sequence>
      <Writer value="1;2;3"/>
      <Writer value="{goal}" out="{copy}"/>
    </Sequence>)"));
  REQUIRE(tree.tickOnce() == Status::Success);
  CHECK(tree.blackboard().get<Eigen::Vector3d>("copy") == Eigen::Vector3d(1, 2, 3));
}

TEST_CASE("A type mismatch between ports sharing a key is an error at creation") {
  const bt::Factory factory = makeFactory();
  try {
    factory.createTreeFromText(bt_test::xmlTree("<Sequence>\n<IntWriter out=\"{x}\"/>\n<Reader d=\"{x}\"/>\n</Sequence>"),
                               "m.xml");
    FAIL("no error");
  } catch (const common::InputError& e) {
    CHECK(e.where().line == 3);
    CHECK_THAT(e.what(), Catch::Contains("double") && Catch::Contains("int"));
  }
}

TEST_CASE("A blackboard entry set before ticking is typed and read through ports") {
  const bt::Factory factory = makeFactory();
  bt::Tree tree = factory.createTreeFromText(bt_test::xmlTree(R"(<Reader d="{speed}"/>)"));
  CHECK_THROWS_AS(tree.tickOnce(), bt::LogicError);  // read before written
  CHECK_THROWS_AS(tree.blackboard().set<int>("speed", 3), bt::LogicError);
  tree.blackboard().set<double>("speed", 0.125);
  REQUIRE(tree.tickOnce() == Status::Success);
  CHECK(tree.blackboard().get<double>("seen_d") == 0.125);
}

TEST_CASE("Output ports need a key and blackboard-only types reject literals") {
  bt::Factory factory = makeFactory();
  CHECK_THROWS_AS(factory.createTreeFromText(bt_test::xmlTree(R"(<IntWriter out="5"/>)")), common::InputError);
  struct Opaque {};
  factory.registerSimpleAction("UsesOpaque", [](bt::Node&) { return Status::Success; },
                               {bt::InputPort<Opaque>("thing")});
  CHECK_THROWS_AS(factory.createTreeFromText(bt_test::xmlTree(R"(<UsesOpaque thing="abc"/>)")), common::InputError);
  CHECK_NOTHROW(factory.createTreeFromText(bt_test::xmlTree(R"(<UsesOpaque thing="{thing}"/>)")));
}

TEST_CASE("SubTree ports are remapped and the subtree blackboard is otherwise isolated") {
  const bt::Factory factory = makeFactory();
  bt::Tree tree = factory.createTreeFromText(R"(
<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence>
      <SubTree ID="Place" target="4;5;6" result="{placed}"/>
      <SubTree ID="Place" target="{placed}"/>
      <SubTree ID="Auto" _autoremap="true"/>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="Place">
    <Sequence>
      <Writer value="{target}" out="{result}"/>
      <IntWriter out="{local}"/>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="Auto">
    <Writer value="{placed}" out="{shared}"/>
  </BehaviorTree>
</root>)");
  REQUIRE(tree.tickOnce() == Status::Success);
  const auto& bb = tree.blackboard();
  CHECK(bb.get<Eigen::Vector3d>("placed") == Eigen::Vector3d(4, 5, 6));
  CHECK(bb.get<Eigen::Vector3d>("shared") == Eigen::Vector3d(4, 5, 6));
  CHECK_FALSE(bb.has("local"));   // not remapped: stays in the subtree
  CHECK_FALSE(bb.has("result"));  // remapped to "placed", not copied under its own name
}

TEST_CASE("A SubTree literal that does not fit the inner port type is an error at creation") {
  const bt::Factory factory = makeFactory();
  CHECK_THROWS_AS(factory.createTreeFromText(R"(<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main"><SubTree ID="P" target="1;2"/></BehaviorTree>
  <BehaviorTree ID="P"><Writer value="{target}"/></BehaviorTree></root>)"),
                  common::InputError);
}

TEST_CASE("Node code reading a port with the wrong type is a logic error") {
  bt::Factory factory;
  factory.registerSimpleAction("Wrong", [](bt::Node& n) {
    static_cast<void>(n.getInput<int>("x"));
    return Status::Success;
  }, {bt::InputPort<double>("x", 1.0, "")});
  bt::Tree tree = factory.createTreeFromText(bt_test::xmlTree("<Wrong/>"));
  CHECK_THROWS_AS(tree.tickOnce(), bt::LogicError);
}
