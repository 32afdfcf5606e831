#include "bt/builtin_leaves.hpp"

namespace bt {

PortsList SleepNode::providedPorts() { return {InputPort<int>("msec", "tree time (ms) to stay Running")}; }

std::string SleepNode::validate() const {
  const PortBinding* b = findPort("msec");
  if (b->entry->written() && static_cast<const TypedEntry<int>&>(*b->entry).value < 0) return "msec must be >= 0";
  return {};
}

// Tree time with Timeout's 1 ns slack (sums of float steps): msec="30" at a 10 ms period succeeds on the
// fourth tick.
Status SleepNode::onStart() {
  const int msec = read(*msec_, "msec");
  if (msec <= 0) return Status::Success;
  until_s_ = now() + 1e-3 * msec - 1e-9;
  return Status::Running;
}

Status SleepNode::onRunning() { return now() >= until_s_ ? Status::Success : Status::Running; }

}  // namespace bt
