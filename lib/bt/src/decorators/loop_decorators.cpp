#include "bt/decorator_nodes.hpp"

namespace bt {
namespace {

std::string checkCount(const Node& node, const char* port, int min) {
  const PortBinding* b = node.findPort(port);
  if (!b->entry->written()) return {};  // from the blackboard: read when ticked
  const int v = static_cast<const TypedEntry<int>&>(*b->entry).value;
  if (v < min && v != -1)
    return std::string(port) + "=" + std::to_string(v) + ": expected -1 (forever) or an integer >= " + std::to_string(min);
  return {};
}

}  // namespace

PortsList RetryNode::providedPorts() {
  return {InputPort<int>("num_attempts", "attempts before giving up; -1: forever")};
}
std::string RetryNode::validate() const { return checkCount(*this, "num_attempts", 1); }

// A failing child is reset and ticked again within the same tick, as in BehaviorTree.CPP v4; a Running
// child hands control back to the tree.
Status RetryNode::tick() {
  if (status() == Status::Idle) setStatus(Status::Running);
  const int max = read(*num_attempts_, "num_attempts");
  while (tries_ < max || max == -1) {
    const Status s = child().executeTick();
    if (s == Status::Running) return s;
    resetChildren();
    if (s == Status::Success || s == Status::Skipped) {
      tries_ = 0;
      return s;
    }
    ++tries_;
  }
  tries_ = 0;
  return Status::Failure;
}

void RetryNode::halt() {
  tries_ = 0;
  resetChildren();
}

PortsList RepeatNode::providedPorts() {
  return {InputPort<int>("num_cycles", "successful runs of the child; -1: forever")};
}
std::string RepeatNode::validate() const { return checkCount(*this, "num_cycles", 0); }

Status RepeatNode::tick() {
  if (status() == Status::Idle) setStatus(Status::Running);
  const int max = read(*num_cycles_, "num_cycles");
  while (cycles_ < max || max == -1) {
    const Status s = child().executeTick();
    if (s == Status::Running) return s;
    resetChildren();
    if (s == Status::Failure || s == Status::Skipped) {
      cycles_ = 0;
      return s;
    }
    ++cycles_;
  }
  cycles_ = 0;
  return Status::Success;
}

void RepeatNode::halt() {
  cycles_ = 0;
  resetChildren();
}

PortsList TimeoutNode::providedPorts() {
  return {InputPort<int>("msec", "tree time (ms) the child may run before it is halted and Failure returned")};
}
std::string TimeoutNode::validate() const {
  const PortBinding* b = findPort("msec");
  if (b->entry->written() && static_cast<const TypedEntry<int>&>(*b->entry).value < 0) return "msec must be >= 0";
  return {};
}

// Tick times are sums of float steps (0.1 - 0.0 may come out as 0.0999...): a deadline within 1 ns
// counts as reached, so msec="50" at a 10 ms tick period fires on the fifth tick, as intended.
constexpr double kTimeSlack_s = 1e-9;

// Measured on the tree clock: the deadline is checked before the child is ticked, so a child is never
// ticked after its deadline (BehaviorTree.CPP's timer thread checks it between ticks, to the same effect).
Status TimeoutNode::tick() {
  if (status() == Status::Idle) setStatus(Status::Running);
  const double limit_s = 1e-3 * read(*msec_, "msec");
  if (!started_) {
    started_ = true;
    start_s_ = now();
  } else if (now() - start_s_ >= limit_s - kTimeSlack_s) {
    started_ = false;
    resetChildren();
    return Status::Failure;
  }
  const Status s = child().executeTick();
  if (s != Status::Running) {
    started_ = false;
    resetChildren();
  }
  return s;
}

PortsList DelayNode::providedPorts() {
  return {InputPort<int>("delay_msec", "tree time (ms) to wait before the child is ticked")};
}
std::string DelayNode::validate() const {
  const PortBinding* b = findPort("delay_msec");
  if (b->entry->written() && static_cast<const TypedEntry<int>&>(*b->entry).value < 0) return "delay_msec must be >= 0";
  return {};
}

// The wait is on tree time, with Timeout's slack: delay_msec="50" at a 10 ms period ticks the child on the
// sixth tick (t = 50 ms).
Status DelayNode::tick() {
  if (status() == Status::Idle) setStatus(Status::Running);
  if (!started_) {
    started_ = true;
    start_s_ = now();
  }
  if (child().status() == Status::Idle && now() - start_s_ < 1e-3 * read(*msec_, "delay_msec") - kTimeSlack_s)
    return Status::Running;
  const Status s = child().executeTick();
  if (s != Status::Running) {
    started_ = false;
    resetChildren();
  }
  return s;
}

void DelayNode::halt() {
  started_ = false;
  resetChildren();
}

void TimeoutNode::halt() {
  started_ = false;
  resetChildren();
}

}  // namespace bt
