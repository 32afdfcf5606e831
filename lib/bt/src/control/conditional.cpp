// IfThenElse and WhileDoElse: child 0 is the condition, child 1 the "then", child 2 (optional) the "else".
#include "bt/control_nodes.hpp"

namespace bt {
namespace {

std::string twoOrThree(const Node& node) {
  const std::size_t n = node.children().size();
  return n == 2 || n == 3 ? std::string() : "needs 2 or 3 children (condition, then, else), found " + std::to_string(n);
}

}  // namespace

std::string IfThenElseNode::validate() const { return twoOrThree(*this); }

// The condition is ticked once; the branch it chose then runs to its end without the condition again.
Status IfThenElseNode::tick() {
  const auto& kids = children();
  if (status() == Status::Idle) setStatus(Status::Running);
  if (branch_ == 0) {
    const Status c = kids[0]->executeTick();
    if (c == Status::Running || c == Status::Skipped) return c;
    if (c == Status::Success) branch_ = 1;
    else if (kids.size() == 3) branch_ = 2;
    else {
      resetChildren();
      return Status::Failure;
    }
  }
  const Status s = kids[branch_]->executeTick();
  if (s == Status::Running) return s;
  halt();
  return s;
}

void IfThenElseNode::halt() {
  branch_ = 0;
  resetChildren();
}

std::string WhileDoElseNode::validate() const { return twoOrThree(*this); }

// The condition is re-ticked every tick: when its answer changes, the running branch is halted first.
Status WhileDoElseNode::tick() {
  const auto& kids = children();
  if (status() == Status::Idle) setStatus(Status::Running);
  const Status c = kids[0]->executeTick();
  if (c == Status::Running || c == Status::Skipped) return c;
  Status s = Status::Failure;
  if (c == Status::Success) {
    if (kids.size() == 3) haltChild(2);
    s = kids[1]->executeTick();
  } else if (kids.size() == 3) {
    haltChild(1);
    s = kids[2]->executeTick();
  }
  if (s == Status::Running) return s;
  resetChildren();
  return s;
}

}  // namespace bt
