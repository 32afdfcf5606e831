#include "bt/decorator_nodes.hpp"

namespace bt {

Status InverterNode::tick() {
  if (status() == Status::Idle) setStatus(Status::Running);
  const Status s = child().executeTick();
  if (s == Status::Running || s == Status::Skipped) return s;
  resetChildren();
  return s == Status::Success ? Status::Failure : Status::Success;
}

Status ForceSuccessNode::tick() {
  if (status() == Status::Idle) setStatus(Status::Running);
  const Status s = child().executeTick();
  if (s == Status::Running || s == Status::Skipped) return s;
  resetChildren();
  return Status::Success;
}

Status ForceFailureNode::tick() {
  if (status() == Status::Idle) setStatus(Status::Running);
  const Status s = child().executeTick();
  if (s == Status::Running || s == Status::Skipped) return s;
  resetChildren();
  return Status::Failure;
}

// A child's Success restarts it on the next tick; only a Failure ends the loop.
Status KeepRunningUntilFailureNode::tick() {
  if (status() == Status::Idle) setStatus(Status::Running);
  const Status s = child().executeTick();
  if (s == Status::Running || s == Status::Skipped) return s;
  resetChildren();
  return s == Status::Success ? Status::Running : Status::Failure;
}

Status SubTreeNode::tick() {
  if (status() == Status::Idle) setStatus(Status::Running);
  return child().executeTick();
}

}  // namespace bt
