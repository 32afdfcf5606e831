// tickOnce must not allocate once the tree is built (tests/support/counting_new.hpp counts every
// allocation of the test_bt binary; it only counts, so other tests are unaffected).
#include <catch2/catch.hpp>

#include "scripted_nodes.hpp"
#include "support/counting_new.hpp"  // the one file of test_bt that includes it

namespace {

/// A stateful action that runs for `period` ticks and reads and writes typed ports.
class Cyclic final : public bt::StatefulActionNode {
 public:
  Cyclic(const std::string& name, const bt::NodeConfig& config) : bt::StatefulActionNode(name, config) {}
  static bt::PortsList providedPorts() {
    return {bt::InputPort<int>("period", 3, ""), bt::InputPort<Eigen::Vector3d>("target", Eigen::Vector3d(1, 2, 3), ""),
            bt::OutputPort<Eigen::Vector3d>("pose", "{pose}", "")};
  }

 private:
  bt::Status onStart() override {
    left_ = getInput<int>("period");
    return bt::Status::Running;
  }
  bt::Status onRunning() override {
    setOutput("pose", getInput<Eigen::Vector3d>("target") * 0.5);
    return --left_ > 0 ? bt::Status::Running : bt::Status::Success;
  }
  void onHalted() override { left_ = 0; }
  int left_ = 0;
};

}  // namespace

TEST_CASE("tickOnce does not allocate after the tree is created") {
  bt::Factory factory;
  factory.registerNodeType<Cyclic>("Cyclic");
  int flips = 0;
  factory.registerSimpleCondition("Flip", [&flips](bt::Node&) {
    return (++flips / 7) % 2 == 0 ? bt::Status::Success : bt::Status::Failure;
  });
  bt::Tree tree = factory.createTreeFromText(bt_test::xmlTree(R"(
    <ReactiveSequence>
      <Fallback><Flip/><Cyclic period="2"/></Fallback>
      <Parallel success_count="-1" failure_count="1">
        <Timeout msec="40"><Cyclic period="5"/></Timeout>
        <RetryUntilSuccessful num_attempts="3"><Cyclic/></RetryUntilSuccessful>
        <SubTree ID="Sub" _autoremap="true"/>
      </Parallel>
    </ReactiveSequence>
  </BehaviorTree>
  <BehaviorTree ID="Sub">
    <SequenceWithMemory><Repeat num_cycles="2"><Cyclic/></Repeat><Inverter><AlwaysFailure/></Inverter></SequenceWithMemory>)"));
  double t = 0.0;
  tree.setClock([&t] { return t; });
  bt::TickTrace trace(tree, 100000);  // reserved: recording stays allocation-free
  tree.tickOnce();
  const long before = test_support::allocationCount();
  for (int k = 0; k < 2000; ++k, t += 0.01) tree.tickOnce();
  tree.haltTree();
  const long after = test_support::allocationCount();
  CHECK(after - before == 0);
  CHECK(trace.transitions().size() > 1000);  // the loop did exercise the tree
  // The counter itself works (so the check above could fail).
  auto probe = std::make_unique<int>(3);
  CHECK(test_support::allocationCount() > after);
}

TEST_CASE("Scripts over numbers and the 4.10 built-in nodes tick without allocating") {
  bt::Factory factory;
  bt::Tree tree = factory.createTreeFromText(bt_test::xmlTree(R"(
    <Sequence>
      <Script code="i := 0; x := 0.0; y := 0.0; on := true; mode := 0"/>
      <KeepRunningUntilFailure><Sequence>
        <Script code="i += 1; x = x * 0.5 + i / 3; mode = i &amp; 3; on = !(x > 1e9) &amp;&amp; true"/>
        <IfThenElse><ScriptCondition code="(i &amp; 1) == 0"/><Sleep msec="20"/>
          <Delay delay_msec="10"><AlwaysSuccess/></Delay></IfThenElse>
        <Switch3 variable="{mode}" case_1="0" case_2="1" case_3="2">
          <AlwaysSuccess _post="x += 1"/><Sleep msec="10" _while="on"/>
          <ForceSuccess><AlwaysFailure _onFailure="x -= 1"/></ForceSuccess><AlwaysSuccess/></Switch3>
        <WhileDoElse><ScriptCondition code="x > 1 ? true : false"/><AlwaysSuccess/><AlwaysSuccess/></WhileDoElse>
        <ParallelAll><AlwaysSuccess _skipIf="i > 5"/><Sleep msec="10"/></ParallelAll>
        <ForceSuccess><TryCatch><AlwaysSuccess _failureIf="(i &amp; 4) != 0"/><AlwaysSuccess/></TryCatch></ForceSuccess>
        <RunOnce><AlwaysSuccess/></RunOnce>
        <LoopInt queue="1;2;3" value="{k}"><Script code="y = y + k"/></LoopInt>
        <Precondition if="i > 0"><AsyncSequence><AlwaysSuccess/><AlwaysSuccess/></AsyncSequence></Precondition>
        <SkipUnlessUpdated entry="i"><AlwaysSuccess/></SkipUnlessUpdated>
        <ForceSuccess><WasEntryUpdated entry="i"/></ForceSuccess>
        <SetBlackboard value="2.5" output_key="y"/>
      </Sequence></KeepRunningUntilFailure>
    </Sequence>)"));
  double t = 0.0;
  tree.setClock([&t] { return t; });
  for (int k = 0; k < 50; ++k, t += 0.01) tree.tickOnce();  // every branch has been reached once
  const long before = test_support::allocationCount();
  for (int k = 0; k < 2000; ++k, t += 0.01) tree.tickOnce();
  const long after = test_support::allocationCount();
  CHECK(after - before == 0);
  CHECK(tree.blackboard().get<int>("i") > 100);  // the loop did run the scripts
  CHECK(tree.blackboard().get<double>("y") >= 2.5);  // SetBlackboard ran: y restarts from 2.5 each cycle
}
