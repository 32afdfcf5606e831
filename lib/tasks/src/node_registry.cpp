#include "tasks/node_registry.hpp"

#include "tasks/peg_ring/nodes.hpp"
#include "tasks/wiping/wiping_nodes.hpp"

namespace tasks {

void registerTaskNodes(bt::Factory& factory) {
  // Without a live task context: enough to build (validate, render) a tree, not to tick it.
  peg_ring::registerPegRingNodes(factory, nullptr);
  wiping::registerWipingNodes(factory, nullptr);
}

}  // namespace tasks
