#include "bt/control_nodes.hpp"

namespace bt {

ReactiveSequenceNode::ReactiveSequenceNode(std::string name, NodeConfig config)
    : ReactiveNode(std::move(name), std::move(config), Status::Failure) {}

// ReactiveSequence with Success and Failure swapped.
ReactiveFallbackNode::ReactiveFallbackNode(std::string name, NodeConfig config)
    : ReactiveNode(std::move(name), std::move(config), Status::Success) {}

// ReactiveSequence (stop_on_ = Failure) and ReactiveFallback (stop_on_ = Success).
// BehaviorTree.CPP v4 semantics, with one guarantee added: while a child other than the running one
// is ticked, the running one is registered as preempted, so that if a stateful action starts in the
// new branch, the old branch is halted *before* that action's onStart() (a robot must stop the old
// motion before commanding a new one). Otherwise the old branch is halted after the new child
// returns Running, exactly as in BehaviorTree.CPP.
Status ReactiveNode::tick() {
  if (status() == Status::Idle) {
    running_ = -1;
    setStatus(Status::Running);
  }
  const auto& kids = children();
  TreeContext& ctx = context();
  std::size_t skipped = 0;
  for (std::size_t i = 0; i < kids.size(); ++i) {
    const std::size_t mark = ctx.preempted.size();
    const bool leaving = running_ >= 0 && static_cast<std::size_t>(running_) != i &&
                         kids[static_cast<std::size_t>(running_)]->status() == Status::Running;
    if (leaving) ctx.preempted.push_back(kids[static_cast<std::size_t>(running_)]);
    const Status s = kids[i]->executeTick();
    if (ctx.preempted.size() > mark) ctx.preempted.resize(mark);
    if (s == Status::Running) {
      for (std::size_t j = 0; j < kids.size(); ++j)
        if (j != i) haltChild(j);
      running_ = static_cast<int>(i);
      return s;
    }
    if (s == stop_on_) {
      resetChildren();
      running_ = -1;
      return s;
    }
    if (s == Status::Skipped) ++skipped;
  }
  resetChildren();
  running_ = -1;
  return skipped == kids.size() ? Status::Skipped : otherOutcome(stop_on_);
}

void ReactiveNode::halt() {
  running_ = -1;
  resetChildren();
}

}  // namespace bt
