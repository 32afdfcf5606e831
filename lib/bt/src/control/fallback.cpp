#include "bt/control_nodes.hpp"

namespace bt {

Status FallbackNode::tick() {
  if (status() == Status::Idle) setStatus(Status::Running);
  const auto& kids = children();
  while (current_ < kids.size()) {
    const Status s = kids[current_]->executeTick();
    if (s == Status::Running) return s;
    if (s == Status::Success) {
      resetChildren();
      current_ = 0;
      return s;
    }
    ++current_;
  }
  resetChildren();
  current_ = 0;
  return Status::Failure;
}

void FallbackNode::halt() {
  current_ = 0;
  resetChildren();
}

}  // namespace bt
