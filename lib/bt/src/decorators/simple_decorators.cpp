#include "bt/decorator_nodes.hpp"

namespace bt {

Status InverterNode::tick() {
  if (status() == Status::Idle) setStatus(Status::Running);
  const Status s = child().executeTick();
  if (s == Status::Running) return s;
  resetChildren();
  return s == Status::Success ? Status::Failure : Status::Success;
}

Status ForceSuccessNode::tick() {
  if (status() == Status::Idle) setStatus(Status::Running);
  const Status s = child().executeTick();
  if (s == Status::Running) return s;
  resetChildren();
  return Status::Success;
}

Status ForceFailureNode::tick() {
  if (status() == Status::Idle) setStatus(Status::Running);
  const Status s = child().executeTick();
  if (s == Status::Running) return s;
  resetChildren();
  return Status::Failure;
}

Status SubTreeNode::tick() {
  if (status() == Status::Idle) setStatus(Status::Running);
  return child().executeTick();
}

}  // namespace bt
