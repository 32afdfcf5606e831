#pragma once
// The node registry of the tasks: every BT leaf node that experiment trees may use
// (experiments/trees/*.xml). `harness tree` and `harness validate` check trees against it.
#include "bt/factory.hpp"

namespace tasks {

/// Registers the peg-ring and wiping leaf nodes (actions and conditions) in `factory`.
void registerTaskNodes(bt::Factory& factory);

}  // namespace tasks
