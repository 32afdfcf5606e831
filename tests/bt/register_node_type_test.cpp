// Factory::registerNodeType<T>(id, args...): the arguments after (name, config) reach every instance,
// copied at registration; the ports come from T::providedPorts(); the category from T's base class.
#include <catch2/catch.hpp>

#include <functional>
#include <stdexcept>

#include "common/input_error.hpp"
#include "scripted_nodes.hpp"

using bt::Status;

namespace {

/// What the nodes act on: a stand-in for a task context owned by the caller.
struct Counter {
  int value = 0;
};

/// Adds `step` (a constructor argument) to the shared counter, scaled by the "times" port.
class Add final : public bt::SyncActionNode {
 public:
  Add(const std::string& name, const bt::NodeConfig& config, Counter* counter, int step)
      : bt::SyncActionNode(name, config), counter_(counter), step_(step) {}
  static bt::PortsList providedPorts() { return {bt::InputPort<int>("times", 1, "how many steps per tick")}; }

 private:
  Status onTick() override {
    counter_->value += step_ * getInput<int>("times");
    return Status::Success;
  }
  Counter* counter_;
  int step_;
};

/// Succeeds while the counter (held by reference) is below `limit`.
class Below final : public bt::ConditionNode {
 public:
  Below(const std::string& name, const bt::NodeConfig& config, const Counter& counter, int limit)
      : bt::ConditionNode(name, config), counter_(counter), limit_(limit) {}

 private:
  Status tick() override { return counter_.value < limit_ ? Status::Success : Status::Failure; }
  const Counter& counter_;
  int limit_;
};

}  // namespace

TEST_CASE("registerNodeType passes the extra arguments to every instance") {
  Counter counter;
  bt::Factory factory;
  int step = 2;
  factory.registerNodeType<Add>("Add", &counter, step);
  factory.registerNodeType<Below>("Below", std::cref(counter), 9);
  step = 100;  // copied at registration: later changes do not reach the nodes
  bt::Tree tree = factory.createTreeFromText(
      bt_test::xmlTree(R"(<Sequence><Add/><Add times="3"/><Below/></Sequence>)"));
  CHECK(tree.tickOnce() == Status::Success);
  CHECK(counter.value == 8);  // 2 + 2*3, through the pointer
  CHECK(tree.tickOnce() == Status::Failure);  // 16 >= 9, seen through the reference
  CHECK(counter.value == 16);
}

TEST_CASE("registerNodeType takes the ports from providedPorts and the category from the base class") {
  Counter counter;
  bt::Factory factory;
  factory.registerNodeType<Add>("Add", &counter, 1);
  factory.registerNodeType<Below>("Below", std::cref(counter), 1);
  const bt::NodeManifest* add = factory.manifest("Add");
  REQUIRE(add != nullptr);
  CHECK(add->category == bt::NodeCategory::Action);
  REQUIRE(add->ports.size() == 1);
  CHECK(add->ports[0].name == "times");
  CHECK(factory.manifest("Below")->category == bt::NodeCategory::Condition);
  CHECK(factory.manifest("Below")->ports.empty());
  // The declared port is checked against the XML like any other.
  CHECK_THROWS_AS(factory.createTreeFromText(bt_test::xmlTree(R"(<Add count="3"/>)")), common::InputError);
  CHECK_THROWS_AS(factory.createTreeFromText(bt_test::xmlTree(R"(<Add times="three"/>)")), common::InputError);
}

TEST_CASE("Two registrations of one type with different arguments are two node IDs") {
  Counter counter;
  bt::Factory factory;
  factory.registerNodeType<Add>("AddOne", &counter, 1);
  factory.registerNodeType<Add>("AddTen", &counter, 10);
  CHECK_THROWS_AS(factory.registerNodeType<Add>("AddOne", &counter, 5), std::logic_error);
  bt::Tree tree = factory.createTreeFromText(bt_test::xmlTree(R"(<Sequence><AddOne/><AddTen/><AddOne/></Sequence>)"));
  CHECK(tree.tickOnce() == Status::Success);
  CHECK(counter.value == 12);
}
