#include <algorithm>

#include "bt/control_nodes.hpp"

namespace bt {

PortsList ParallelAllNode::providedPorts() {
  return {InputPort<int>("max_failures", 1, "failed children that make the node fail; negative n: children + n + 1")};
}

std::string ParallelAllNode::validate() const {
  const PortBinding* b = findPort("max_failures");
  if (!b->entry->written()) return {};
  const int v = static_cast<const TypedEntry<int>&>(*b->entry).value;
  if (ParallelNode::resolveThreshold(v, children().size()) > static_cast<int>(children().size()))
    return "max_failures=" + std::to_string(v) + " exceeds the " + std::to_string(children().size()) +
           " children: the node could never fail";
  return {};
}

void ParallelAllNode::afterChildrenAttached() {
  done_.assign(children().size(), false);
  max_failures_ = &inputStorage<int>("max_failures");
}

// Every child runs to its end (none is halted because another failed); the verdict comes once all are done.
Status ParallelAllNode::tick() {
  const auto& kids = children();
  const int threshold = ParallelNode::resolveThreshold(read(*max_failures_, "max_failures"), kids.size());
  if (threshold > static_cast<int>(kids.size())) badInput("max_failures exceeds the number of children");
  if (status() == Status::Idle) setStatus(Status::Running);
  std::size_t skipped = 0;
  for (std::size_t i = 0; i < kids.size(); ++i) {
    if (done_[i]) continue;
    const Status s = kids[i]->executeTick();
    if (s == Status::Skipped) ++skipped;
    if (!isCompleted(s)) continue;
    done_[i] = true;
    ++finished_;
    failures_ += s == Status::Failure ? 1 : 0;
  }
  if (skipped == kids.size()) return Status::Skipped;
  if (finished_ + skipped < kids.size()) return Status::Running;
  const Status result = failures_ >= threshold ? Status::Failure : Status::Success;
  halt();
  return result;
}

void ParallelAllNode::halt() {
  std::fill(done_.begin(), done_.end(), false);
  finished_ = 0;
  failures_ = 0;
  resetChildren();
}

}  // namespace bt
