// tickOnce must not allocate once the tree is built. This file replaces the global operator new with a
// counting one for the whole test_bt binary: it only counts (then calls malloc), so other tests are
// unaffected; the count is read only here.
#include <catch2/catch.hpp>

#include <atomic>
#include <cstdlib>
#include <new>

#include "scripted_nodes.hpp"

namespace {
std::atomic<std::size_t> g_allocations{0};

void* countedAlloc(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
}  // namespace

void* operator new(std::size_t size) { return countedAlloc(size); }
void* operator new[](std::size_t size) { return countedAlloc(size); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return std::malloc(size == 0 ? 1 : size);
}
void* operator new(std::size_t size, std::align_val_t align) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  const std::size_t a = static_cast<std::size_t>(align);
  if (void* p = std::aligned_alloc(a, (size + a - 1) / a * a)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }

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
  const std::size_t before = g_allocations.load();
  for (int k = 0; k < 2000; ++k, t += 0.01) tree.tickOnce();
  tree.haltTree();
  const std::size_t after = g_allocations.load();
  CHECK(after - before == 0);
  CHECK(trace.transitions().size() > 1000);  // the loop did exercise the tree
  // The counter itself works (so the check above could fail).
  auto probe = std::make_unique<int>(3);
  CHECK(g_allocations.load() > after);
}
