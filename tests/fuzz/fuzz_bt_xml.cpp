// BehaviorTree.CPP v4 XML with the task nodes registered (as `harness validate` and `harness run` build
// trees), then the same tree built with stand-ins for the task nodes (same IDs, categories and ports; each
// tick's outcome taken from the input) and ticked, so the control and decorator nodes run on any shape.
#include "bt/factory.hpp"
#include "fuzz_support.hpp"
#include "tasks/node_registry.hpp"

namespace {

const bt::Factory& taskFactory() {
  static const bt::Factory factory = [] {
    bt::Factory f;
    tasks::registerTaskNodes(f);
    return f;
  }();
  return factory;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string xml = fuzz::text(data, size);
  if (!fuzz::acceptsOrRejects([&] { (void)taskFactory().createTreeFromText(xml, "fuzz.xml"); })) return 0;
  std::size_t cursor = 0;
  const auto nextByte = [&] { return size > 0 ? data[cursor++ % size] : std::uint8_t{0}; };
  static constexpr bt::Status kScript[] = {bt::Status::Success, bt::Status::Failure, bt::Status::Running};
  const auto action = [&](bt::Node&) { return kScript[nextByte() % 3]; };
  const auto condition = [&](bt::Node&) { return kScript[nextByte() % 2]; };  // never Running
  bt::Factory ticking;
  const bt::Factory plain;
  for (const auto& [id, manifest] : taskFactory().manifests()) {
    if (plain.manifest(id) != nullptr) continue;  // a built-in node: the real one
    if (manifest.category == bt::NodeCategory::Condition) ticking.registerSimpleCondition(id, condition, manifest.ports);
    else ticking.registerSimpleAction(id, action, manifest.ports);
  }
  // A port value that only a tick reads (a Delay's msec from the blackboard) may still be bad input.
  fuzz::acceptsOrRejects([&] {
    bt::Tree tree = ticking.createTreeFromText(xml, "fuzz.xml");
    for (int i = 0; i < 64; ++i) tree.tickOnce();
  });
  return 0;
}
