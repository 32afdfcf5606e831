#include "bt/control_nodes.hpp"

namespace bt {

// Sequence with Success and Failure swapped: the first child that succeeds ends it.
FallbackNode::FallbackNode(std::string name, NodeConfig config)
    : OrderedNode(std::move(name), std::move(config), Status::Success, /*keep_position=*/false) {}

}  // namespace bt

namespace bt {

AsyncFallbackNode::AsyncFallbackNode(std::string name, NodeConfig config)
    : OrderedNode(std::move(name), std::move(config), Status::Success, /*keep_position=*/false, /*async=*/true) {}

}  // namespace bt
