#include "bt/leaf_nodes.hpp"

namespace bt {

Status SyncActionNode::tick() {
  const Status s = onTick();
  if (s == Status::Running) throw LogicError(path() + ": a synchronous action returned RUNNING");
  return s;
}

Status StatefulActionNode::tick() {
  if (status() == Status::Running) return onRunning();
  // A finished action that its parent did not reset keeps its result (as in BehaviorTree.CPP).
  if (isCompleted(status())) return status();
  // Starting: whatever a reactive ancestor is leaving must stop first (halt before start).
  context().flushPreemptions();
  const Status s = onStart();
  if (s == Status::Idle) throw LogicError(path() + ": onStart() returned IDLE");
  return s;
}

}  // namespace bt
