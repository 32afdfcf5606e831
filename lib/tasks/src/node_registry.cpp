#include "tasks/node_registry.hpp"

namespace tasks {

void registerTaskNodes(bt::Factory& factory) {
  // The tasks add their leaf nodes here (peg_ring/, wiping/), e.g.
  //   factory.registerNodeType<peg_ring::InsertAction>("Insert");
  static_cast<void>(factory);
}

}  // namespace tasks
