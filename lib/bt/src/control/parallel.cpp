#include <algorithm>

#include "bt/control_nodes.hpp"

namespace bt {

ParallelNode::ParallelNode(std::string name, NodeConfig config) : ControlNode(std::move(name), std::move(config)) {}

PortsList ParallelNode::providedPorts() {
  return {InputPort<int>("success_count", -1, "children that must succeed; negative n: children + n + 1"),
          InputPort<int>("failure_count", 1, "children whose failure fails the node; negative n: children + n + 1")};
}

int ParallelNode::resolveThreshold(int count, std::size_t children) {
  return count < 0 ? std::max(static_cast<int>(children) + count + 1, 0) : count;
}

std::string ParallelNode::validate() const {
  const std::size_t n = children().size();
  for (const char* port : {"success_count", "failure_count"}) {
    const PortBinding* b = findPort(port);
    if (!b->entry->written()) continue;  // from the blackboard: checked when ticked
    const int value = static_cast<const TypedEntry<int>&>(*b->entry).value;
    const int threshold = resolveThreshold(value, n);
    if (threshold > static_cast<int>(n) || threshold == 0)
      return std::string("Parallel ") + port + "=" + std::to_string(value) + " resolves to " + std::to_string(threshold) +
             " of " + std::to_string(n) + " children: the node could never finish that way";
  }
  return {};
}

void ParallelNode::afterChildrenAttached() {
  done_.assign(children().size(), Status::Idle);
  success_count_ = &inputStorage<int>("success_count");
  failure_count_ = &inputStorage<int>("failure_count");
}

void ParallelNode::clear() {
  std::fill(done_.begin(), done_.end(), Status::Idle);
  successes_ = 0;
  failures_ = 0;
}

Status ParallelNode::tick() {
  const auto& kids = children();
  const std::size_t n = kids.size();
  if (status() == Status::Idle) setStatus(Status::Running);
  const int need_success = resolveThreshold(read(*success_count_, "success_count"), n);
  const int need_failure = resolveThreshold(read(*failure_count_, "failure_count"), n);
  if (need_success > static_cast<int>(n) || need_failure > static_cast<int>(n))
    badInput("success_count or failure_count exceeds the number of children");
  std::size_t skipped = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (done_[i] == Status::Idle) {
      const Status s = kids[i]->executeTick();
      skipped += s == Status::Skipped ? 1 : 0;
      if (s == Status::Success) {
        done_[i] = s;
        ++successes_;
      } else if (s == Status::Failure) {
        done_[i] = s;
        ++failures_;
      }
    }
    if (successes_ >= need_success) {
      clear();
      resetChildren();
      return Status::Success;
    }
    // Failure once failure_count children failed, or when too few remain to reach success_count.
    if (static_cast<int>(n) - failures_ < need_success || failures_ >= need_failure) {
      clear();
      resetChildren();
      return Status::Failure;
    }
  }
  if (skipped == n) {
    clear();
    return Status::Skipped;
  }
  return Status::Running;
}

void ParallelNode::halt() {
  clear();
  resetChildren();
}

}  // namespace bt
