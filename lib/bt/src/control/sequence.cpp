#include "bt/control_nodes.hpp"

namespace bt {

Status SequenceNode::tick() {
  if (status() == Status::Idle) setStatus(Status::Running);
  const auto& kids = children();
  while (current_ < kids.size()) {
    const Status s = kids[current_]->executeTick();
    if (s == Status::Running) return s;
    if (s == Status::Failure) {
      resetChildren();
      current_ = 0;
      return s;
    }
    ++current_;
  }
  resetChildren();
  current_ = 0;
  return Status::Success;
}

void SequenceNode::halt() {
  current_ = 0;
  resetChildren();
}

Status SequenceWithMemoryNode::tick() {
  if (status() == Status::Idle) setStatus(Status::Running);
  const auto& kids = children();
  while (current_ < kids.size()) {
    const Status s = kids[current_]->executeTick();
    if (s == Status::Running) return s;
    if (s == Status::Failure) {
      // Keep the position: the next tick retries this child, finished ones are not redone.
      haltChildren(current_);
      return s;
    }
    ++current_;
  }
  resetChildren();
  current_ = 0;
  return Status::Success;
}

}  // namespace bt
