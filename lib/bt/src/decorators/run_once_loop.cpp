// RunOnce and the Loop family: decorators that remember where they are between runs of the child.
#include "bt/decorator_nodes.hpp"

namespace bt {

PortsList RunOnceNode::providedPorts() {
  return {InputPort<bool>("then_skip", true, "after the first run: Skipped (true) or the first run's result (false)")};
}

Status RunOnceNode::tick() {
  if (done_) return read(*then_skip_, "then_skip") ? Status::Skipped : result_;
  if (status() == Status::Idle) setStatus(Status::Running);
  const Status s = child().executeTick();
  if (isCompleted(s)) {
    done_ = true;
    result_ = s;
    resetChildren();
  }
  return s;
}

template <class T>
PortsList LoopNode<T>::providedPorts() {
  return {InputPort<std::vector<T>>("queue", "the values, e.g. \"1;2;3\" or a {key}"),
          InputPort<Status>("if_empty", Status::Success, "returned when the queue is (or ran) empty"),
          OutputPort<T>("value", "the element the child runs with")};
}

template <class T>
void LoopNode<T>::afterChildrenAttached() {
  queue_ = &inputStorage<std::vector<T>>("queue");
  if_empty_ = &inputStorage<Status>("if_empty");
}

// One element per run of the child, and one run per tick: Running after each run that is not the last.
template <class T>
Status LoopNode<T>::tick() {
  if (status() == Status::Idle) {
    next_ = 0;
    child_running_ = false;
  }
  const std::vector<T>& queue = read(*queue_, "queue");
  if (!child_running_) {
    if (next_ >= queue.size()) {
      next_ = 0;
      return read(*if_empty_, "if_empty");
    }
    setOutput("value", static_cast<T>(queue[next_++]));
  }
  if (status() == Status::Idle) setStatus(Status::Running);
  const Status s = child().executeTick();
  child_running_ = s == Status::Running;
  if (isCompleted(s)) resetChildren();
  if (s == Status::Failure) {
    next_ = 0;
    return s;
  }
  return Status::Running;
}

template <class T>
void LoopNode<T>::halt() {
  next_ = 0;
  child_running_ = false;
  resetChildren();
}

template class LoopNode<int>;
template class LoopNode<double>;
template class LoopNode<bool>;
template class LoopNode<std::string>;

PortsList PreconditionNode::providedPorts() {
  return {ScriptPort("if", "checked when the child starts"),
          InputPort<Status>("else", Status::Failure, "returned when `if` does not hold")};
}

void PreconditionNode::afterChildrenAttached() {
  if_ = &scriptPort("if");
  else_ = &inputStorage<Status>("else");
}

// The condition gates the start only: a running child is not re-checked (BehaviorTree.CPP v4).
Status PreconditionNode::tick() {
  if (child().status() != Status::Running) {
    if (!if_->evaluateBool()) return read(*else_, "else");
  }
  if (status() == Status::Idle) setStatus(Status::Running);
  const Status s = child().executeTick();
  if (isCompleted(s)) resetChildren();
  return s;
}

PortsList EntryUpdatedNode::providedPorts() {
  return {TextPort("entry", std::nullopt, "the blackboard key watched, as key or {key}")};
}

void EntryUpdatedNode::afterChildrenAttached() {
  key_ = getInput<std::string>("entry");
  if (key_.size() >= 2 && key_.front() == '{' && key_.back() == '}') key_ = key_.substr(1, key_.size() - 2);
  entry_ = blackboard().find(key_);
}

Status EntryUpdatedNode::tick() {
  if (!child_running_) {
    if (entry_ == nullptr) entry_ = blackboard().find(key_);  // created after the build, by code
    if (entry_ == nullptr || entry_->version() == seen_) return not_updated_;
    seen_ = entry_->version();
  }
  if (status() == Status::Idle) setStatus(Status::Running);
  const Status s = child().executeTick();
  child_running_ = s == Status::Running;
  if (isCompleted(s)) resetChildren();
  return s;
}

void EntryUpdatedNode::halt() {
  child_running_ = false;
  resetChildren();
}

}  // namespace bt
