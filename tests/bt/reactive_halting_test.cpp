// Memory versus reactive behaviour: a child fails, or a condition flips while an action runs.
#include <catch2/catch.hpp>

#include "scripted_nodes.hpp"

using bt::Status;

namespace {

using bt_test::Fixture;

}  // namespace

TEST_CASE("A condition that flips while an action runs halts it only under ReactiveSequence") {
  for (const char* control : {"Sequence", "SequenceWithMemory", "ReactiveSequence"}) {
    INFO(control);
    Fixture fx;
    bt::Tree tree = fx.make(std::string("<") + control + R"(><Cond name="safe"/><Act name="move"/></)" + control + ">");
    CHECK(tree.tickOnce() == Status::Running);  // safe: Success, move: Running
    fx.script.steady["safe"] = Status::Failure;
    const Status second = tree.tickOnce();
    if (std::string(control) == "ReactiveSequence") {
      CHECK(second == Status::Failure);
      CHECK(fx.script.count("halt:move") == 1);
      CHECK(fx.script.count("check:safe") == 2);
      CHECK(tree.nodes()[2]->status() == Status::Idle);
    } else {
      CHECK(second == Status::Running);  // the condition is not re-checked while the action runs
      CHECK(fx.script.count("run:move") == 1);
      CHECK(fx.script.count("halt:move") == 0);
      CHECK(fx.script.count("check:safe") == 1);
    }
  }
}

TEST_CASE("After a failure Sequence restarts from the first child but SequenceWithMemory resumes") {
  for (const char* control : {"Sequence", "SequenceWithMemory"}) {
    INFO(control);
    Fixture fx;
    bt::Tree tree = fx.make(std::string("<") + control +
                            R"(><Act name="a"/><Act name="b"/><Act name="c"/></)" + control + ">");
    fx.script.script["a"] = {Status::Success};
    fx.script.script["b"] = {Status::Failure, Status::Success};
    fx.script.steady["a"] = Status::Success;
    fx.script.steady["c"] = Status::Success;
    CHECK(tree.tickOnce() == Status::Failure);
    CHECK(tree.tickOnce() == Status::Success);
    const bool memory = std::string(control) == "SequenceWithMemory";
    CHECK(fx.script.count("start:a") == (memory ? 1 : 2));
    CHECK(fx.script.count("start:b") == 2);
    CHECK(fx.script.count("start:c") == 1);
  }
}

TEST_CASE("ReactiveFallback halts the running recovery as soon as the goal condition holds") {
  Fixture fx;
  bt::Tree tree = fx.make(R"(<ReactiveFallback><Cond name="goal"/><Act name="recover"/></ReactiveFallback>)");
  fx.script.steady["goal"] = Status::Failure;
  CHECK(tree.tickOnce() == Status::Running);
  CHECK(tree.tickOnce() == Status::Running);
  fx.script.steady["goal"] = Status::Success;
  CHECK(tree.tickOnce() == Status::Success);
  CHECK(fx.script.count("halt:recover") == 1);
  CHECK(fx.script.count("start:recover") == 1);
  CHECK(fx.script.count("run:recover") == 1);
}

// The wiping task under a human push (paper §IV.A, experiment 2), as a reactive back-chaining tree:
// each step is Fallback(goal reached?, do it). The push moves the arm off the wiping start while
// Wipe runs. Expected: Wipe halted exactly once and before MoveToStart starts; the approach (already
// achieved) is not redone; after the return, Wipe resumes.
TEST_CASE("Human disturbance in reactive back-chaining halts once and redoes no finished step") {
  Fixture fx;
  bt::Tree tree = fx.make(R"(
    <ReactiveSequence>
      <Fallback><Cond name="approached"/><Act name="Approach"/></Fallback>
      <Fallback><Cond name="at_start"/><Act name="MoveToStart"/></Fallback>
      <Fallback><Cond name="wiped"/><Act name="Wipe"/></Fallback>
    </ReactiveSequence>)");
  auto& s = fx.script;
  s.steady = {{"approached", Status::Failure}, {"at_start", Status::Failure}, {"wiped", Status::Failure}};
  CHECK(tree.tickOnce() == Status::Running);  // Approach starts
  s.script["Approach"] = {Status::Success};
  CHECK(tree.tickOnce() == Status::Running);  // Approach done; MoveToStart starts
  s.steady["approached"] = Status::Success;
  s.script["MoveToStart"] = {Status::Success};
  CHECK(tree.tickOnce() == Status::Running);  // at start; Wipe starts
  s.steady["at_start"] = Status::Success;
  CHECK(tree.tickOnce() == Status::Running);  // Wipe runs
  CHECK(s.count("start:Wipe") == 1);

  // The push: the arm is no longer at the wiping start.
  s.steady["at_start"] = Status::Failure;
  const std::size_t push = s.events.size();
  CHECK(tree.tickOnce() == Status::Running);
  const int halt_wipe = s.indexOf("halt:Wipe", push);
  const int restart = s.indexOf("start:MoveToStart", push);
  REQUIRE(halt_wipe >= 0);
  REQUIRE(restart >= 0);
  CHECK(halt_wipe < restart);  // halted before the return motion is commanded

  s.script["MoveToStart"] = {Status::Success};
  CHECK(tree.tickOnce() == Status::Running);  // back at start; Wipe resumes
  s.steady["at_start"] = Status::Success;
  s.script["Wipe"] = {Status::Running, Status::Success};
  CHECK(tree.tickOnce() == Status::Running);
  s.steady["wiped"] = Status::Success;
  CHECK(tree.tickOnce() == Status::Success);

  CHECK(s.count("halt:Wipe") == 1);
  CHECK(s.count("start:Approach") == 1);  // the finished approach is not redone
  CHECK(s.count("start:MoveToStart") == 2);
  CHECK(s.count("start:Wipe") == 2);
  CHECK(s.count("halt:MoveToStart") == 0);
}

TEST_CASE("The same disturbance under a memory Sequence is not noticed") {
  Fixture fx;
  bt::Tree tree = fx.make(R"(
    <Sequence>
      <Fallback><Cond name="at_start"/><Act name="MoveToStart"/></Fallback>
      <Fallback><Cond name="wiped"/><Act name="Wipe"/></Fallback>
    </Sequence>)");
  auto& s = fx.script;
  s.steady = {{"at_start", Status::Success}, {"wiped", Status::Failure}};
  CHECK(tree.tickOnce() == Status::Running);
  s.steady["at_start"] = Status::Failure;
  CHECK(tree.tickOnce() == Status::Running);
  CHECK(s.count("halt:Wipe") == 0);
  CHECK(s.count("start:MoveToStart") == 0);
  CHECK(s.count("check:at_start") == 1);
}

TEST_CASE("haltTree halts every running node exactly once and leaves the tree Idle") {
  Fixture fx;
  bt::Tree tree = fx.make(R"(
    <Parallel success_count="-1" failure_count="1">
      <Act name="a"/>
      <Sequence><Act name="b"/></Sequence>
      <Timeout msec="1000"><Act name="c"/></Timeout>
    </Parallel>)");
  CHECK(tree.tickOnce() == Status::Running);
  tree.haltTree();
  for (const char* n : {"a", "b", "c"}) CHECK(fx.script.count(std::string("halt:") + n) == 1);
  for (const bt::Node* node : tree.nodes()) CHECK(node->status() == Status::Idle);
  tree.haltTree();  // nothing runs: nothing to halt
  for (const char* n : {"a", "b", "c"}) CHECK(fx.script.count(std::string("halt:") + n) == 1);
}

TEST_CASE("A Condition returning Running is a logic error") {
  bt::Factory factory;
  factory.registerSimpleCondition("Bad", [](bt::Node&) { return Status::Running; });
  bt::Tree tree = factory.createTreeFromText(bt_test::xmlTree("<Bad/>"));
  CHECK_THROWS_AS(tree.tickOnce(), bt::LogicError);
}
