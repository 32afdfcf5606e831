// Per-node tick cost of the behavior-tree engine. Target: <= 15 ns per node tick
// (BehaviorTree.CPP 4.10 takes about 150 ns per node on this kind of machine).
// The counter per_node = CPU time / number of node ticks (every executeTick, counted by the engine).
#include <benchmark/benchmark.h>

#include <numeric>
#include <string>

#include "bt/bt.hpp"

namespace {

class AlwaysTrue final : public bt::ConditionNode {
 public:
  AlwaysTrue(const std::string& name, const bt::NodeConfig& config) : bt::ConditionNode(name, config) {}

 private:
  bt::Status tick() override { return bt::Status::Success; }
};

/// Runs for `ticks` ticks, then succeeds; reads and writes typed ports each tick like a skill node.
class Motion final : public bt::StatefulActionNode {
 public:
  Motion(const std::string& name, const bt::NodeConfig& config) : bt::StatefulActionNode(name, config) {}
  static bt::PortsList providedPorts() {
    return {bt::InputPort<int>("ticks", 1, ""), bt::InputPort<Eigen::Vector3d>("goal", Eigen::Vector3d::Zero(), ""),
            bt::OutputPort<Eigen::Vector3d>("cmd", "{cmd}", "")};
  }

 private:
  bt::Status onStart() override {
    left_ = getInput<int>("ticks");
    return bt::Status::Running;
  }
  bt::Status onRunning() override {
    setOutput("cmd", getInput<Eigen::Vector3d>("goal"));
    return --left_ > 0 ? bt::Status::Running : bt::Status::Success;
  }
  void onHalted() override {}
  int left_ = 0;
};

std::uint64_t nodeTicks(const bt::Tree& tree) {
  std::uint64_t n = 0;
  for (const bt::Node* node : tree.nodes()) n += node->counts().ticks;
  return n;
}

void run(benchmark::State& state, bt::Tree& tree) {
  const std::uint64_t before = nodeTicks(tree);
  for (auto _ : state) benchmark::DoNotOptimize(tree.tickOnce());
  const double ticks = static_cast<double>(nodeTicks(tree) - before);
  // Seconds of CPU time per node tick (shown with an SI prefix: "8n" = 8 ns).
  state.counters["per_node"] = benchmark::Counter(ticks, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["nodes_per_tick"] = ticks / static_cast<double>(state.iterations());
}

std::string sequenceOf(const std::string& control, const std::string& leaf, int n, const std::string& tail = "") {
  std::string body = "<" + control + ">";
  for (int i = 0; i < n; ++i) body += "<" + leaf + "/>";
  body += tail + "</" + control + ">";
  return R"(<root BTCPP_format="4"><BehaviorTree ID="Main">)" + body + "</BehaviorTree></root>";
}

void BM_SequenceOf100Conditions(benchmark::State& state) {
  bt::Factory factory;
  factory.registerNodeType<AlwaysTrue>("AlwaysTrue");
  bt::Tree tree = factory.createTreeFromText(sequenceOf("Sequence", "AlwaysTrue", 100));
  run(state, tree);
}
BENCHMARK(BM_SequenceOf100Conditions);

void BM_SequenceOf100SimpleConditions(benchmark::State& state) {
  bt::Factory factory;
  bool flag = true;
  factory.registerSimpleCondition("Flag", [&flag](bt::Node&) { return flag ? bt::Status::Success : bt::Status::Failure; });
  bt::Tree tree = factory.createTreeFromText(sequenceOf("Sequence", "Flag", 100));
  run(state, tree);
}
BENCHMARK(BM_SequenceOf100SimpleConditions);

// 100 guard conditions re-checked every tick in front of a running action.
void BM_ReactiveSequence100ConditionsAndAction(benchmark::State& state) {
  bt::Factory factory;
  factory.registerNodeType<AlwaysTrue>("AlwaysTrue");
  factory.registerNodeType<Motion>("Motion");
  bt::Tree tree = factory.createTreeFromText(
      sequenceOf("ReactiveSequence", "AlwaysTrue", 100, R"(<Motion ticks="1000000000"/>)"));
  run(state, tree);
}
BENCHMARK(BM_ReactiveSequence100ConditionsAndAction);

// The shape of the paper's Fig. 9 (assembly task): one Sequence, two Fallbacks, one Parallel, two
// Conditions, five Actions. The actions run a few ticks each, so every tick of the benchmark walks
// a different part of the tree, as during an experiment.
void BM_PegRingTree(benchmark::State& state) {
  bt::Factory factory;
  factory.registerNodeType<Motion>("Motion");
  int contact_ticks = 0;
  factory.registerSimpleCondition("NoContact", [&contact_ticks](bt::Node&) {
    return ++contact_ticks % 5 == 0 ? bt::Status::Failure : bt::Status::Success;
  });
  int inserted_ticks = 0;
  factory.registerSimpleCondition("Inserted", [&inserted_ticks](bt::Node&) {
    return ++inserted_ticks % 3 == 0 ? bt::Status::Success : bt::Status::Failure;
  });
  bt::Tree tree = factory.createTreeFromText(R"(
<root BTCPP_format="4" main_tree_to_execute="PegRing">
  <BehaviorTree ID="PegRing">
    <Sequence>
      <Motion name="ApproachRing" ticks="3" goal="0;0;0.1"/>
      <Fallback name="InsertOrCorrect">
        <Parallel name="Insert" success_count="-1" failure_count="1">
          <Motion name="MoveDown" ticks="4" goal="0;0;-0.02"/>
          <NoContact/>
        </Parallel>
        <Motion name="PredictOffsetBLS" ticks="1"/>
      </Fallback>
      <Fallback name="Finish">
        <Inserted/>
        <Motion name="Realign" ticks="2"/>
      </Fallback>
      <Motion name="Retract" ticks="2" goal="0;0;0.1"/>
    </Sequence>
  </BehaviorTree>
</root>)");
  run(state, tree);
}
BENCHMARK(BM_PegRingTree);

}  // namespace
