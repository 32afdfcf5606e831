#include "bt/control_nodes.hpp"

namespace bt {

// A Failure resets every child and ends the sequence; the next tick starts again at child 0.
SequenceNode::SequenceNode(std::string name, NodeConfig config)
    : OrderedNode(std::move(name), std::move(config), Status::Failure, /*keep_position=*/false) {}

// A Failure (or a halt) keeps the position: the next tick re-ticks the failed child, finished ones are not redone.
SequenceWithMemoryNode::SequenceWithMemoryNode(std::string name, NodeConfig config)
    : OrderedNode(std::move(name), std::move(config), Status::Failure, /*keep_position=*/true) {}

}  // namespace bt

namespace bt {

AsyncSequenceNode::AsyncSequenceNode(std::string name, NodeConfig config)
    : OrderedNode(std::move(name), std::move(config), Status::Failure, /*keep_position=*/false, /*async=*/true) {}

}  // namespace bt
