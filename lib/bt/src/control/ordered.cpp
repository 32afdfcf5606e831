#include "bt/control_nodes.hpp"

namespace bt {

Status otherOutcome(Status stop_on) noexcept { return stop_on == Status::Failure ? Status::Success : Status::Failure; }

// Sequence and SequenceWithMemory (stop_on_ = Failure) and Fallback (stop_on_ = Success).
Status OrderedNode::tick() {
  if (status() == Status::Idle) setStatus(Status::Running);
  const auto& kids = children();
  while (current_ < kids.size()) {
    const Status s = kids[current_]->executeTick();
    if (s == Status::Running) return s;
    if (s == stop_on_) {
      if (keep_position_) {
        // The next tick retries this child; the finished ones before it are not redone.
        haltChildren(current_);
      } else {
        resetChildren();
        current_ = 0;
      }
      return s;
    }
    ++current_;
  }
  resetChildren();
  current_ = 0;
  return otherOutcome(stop_on_);
}

void OrderedNode::halt() {
  if (!keep_position_) current_ = 0;  // SequenceWithMemory keeps it across a halt (BehaviorTree.CPP v4)
  resetChildren();
}

}  // namespace bt
