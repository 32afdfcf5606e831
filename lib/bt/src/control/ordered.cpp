#include "bt/control_nodes.hpp"

namespace bt {

Status otherOutcome(Status stop_on) noexcept { return stop_on == Status::Failure ? Status::Success : Status::Failure; }

// Sequence and SequenceWithMemory (stop_on_ = Failure) and Fallback (stop_on_ = Success), and their
// Async variants. Two instantiations, so that the plain nodes' loop carries nothing of the async one.
Status OrderedNode::tick() {
  if (status() == Status::Idle) {
    skipped_ = 0;
    setStatus(Status::Running);
  }
  return async_ ? run<true>() : run<false>();
}

template <bool kAsync>
Status OrderedNode::run() {
  const auto& kids = children();
  while (current_ < kids.size()) {
    Node& child = *kids[current_];
    const bool started_now = kAsync && child.status() == Status::Idle;
    const Status s = child.executeTick();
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
    if (s == Status::Skipped) {
      ++skipped_;
    } else if (kAsync && started_now && current_ < kids.size()) {
      // Yield between children, so that a reactive parent sees the tree between two synchronous steps.
      return Status::Running;
    }
  }
  const bool all_skipped = skipped_ == kids.size();
  resetChildren();
  current_ = 0;
  skipped_ = 0;
  return all_skipped ? Status::Skipped : otherOutcome(stop_on_);
}

void OrderedNode::halt() {
  if (!keep_position_) current_ = 0;  // SequenceWithMemory keeps it across a halt (BehaviorTree.CPP v4)
  resetChildren();
}

}  // namespace bt
