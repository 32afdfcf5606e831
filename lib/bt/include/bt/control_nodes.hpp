#pragma once
// Control-flow nodes with BehaviorTree.CPP v4 names and semantics (paper Table I: →, ?, ⇉).
//
//  Sequence           ticks children in order; Running: returns Running and resumes that child next tick;
//                     Failure: resets all children and returns Failure (next tick restarts at child 0).
//  SequenceWithMemory like Sequence, but a Failure keeps the position: the next tick re-ticks the failed child.
//  ReactiveSequence   ticks from child 0 on every tick; a Running child makes it halt every other child.
//  Fallback           Sequence with Success and Failure swapped.
//  ReactiveFallback   ReactiveSequence with Success and Failure swapped.
//  Parallel           ticks every unfinished child each tick; Success once success_count children succeeded,
//                     Failure once failure_count failed or success became impossible. A negative count n
//                     means "children + n + 1" (-1 = all). Defaults: success_count=-1, failure_count=1.
#include <cstddef>
#include <string>
#include <vector>

#include "bt/node.hpp"

namespace bt {

class ControlNode : public Node {
 public:
  ControlNode(std::string name, NodeConfig config) : Node(std::move(name), std::move(config), NodeCategory::Control) {}

 protected:
  void halt() override { resetChildren(); }
};

/// The other finished status: Success <-> Failure (what a Sequence returns when no child stopped it).
Status otherOutcome(Status stop_on) noexcept;

/// Shared by Sequence, SequenceWithMemory and Fallback: ticks the children in order and resumes a
/// Running child on the next tick. A child returning `stop_on` (Failure for the sequences, Success for
/// Fallback) ends the node with that status; the other outcome moves on to the next child. With
/// `keep_position`, a stop and a halt keep the position, so the next tick re-ticks the child that stopped it.
class OrderedNode : public ControlNode {
 public:
  OrderedNode(std::string name, NodeConfig config, Status stop_on, bool keep_position)
      : ControlNode(std::move(name), std::move(config)), stop_on_(stop_on), keep_position_(keep_position) {}

 private:
  Status tick() final;
  void halt() final;
  Status stop_on_;
  bool keep_position_;
  std::size_t current_ = 0;
};

class SequenceNode final : public OrderedNode {
 public:
  SequenceNode(std::string name, NodeConfig config);
};

class SequenceWithMemoryNode final : public OrderedNode {
 public:
  SequenceWithMemoryNode(std::string name, NodeConfig config);
};

class FallbackNode final : public OrderedNode {
 public:
  FallbackNode(std::string name, NodeConfig config);
};

/// Shared by ReactiveSequence and ReactiveFallback: `stop_on` is the status that ends the loop.
class ReactiveNode : public ControlNode {
 public:
  ReactiveNode(std::string name, NodeConfig config, Status stop_on)
      : ControlNode(std::move(name), std::move(config)), stop_on_(stop_on) {}

 private:
  Status tick() final;
  void halt() final;
  Status stop_on_;
  int running_ = -1;
};

class ReactiveSequenceNode final : public ReactiveNode {
 public:
  ReactiveSequenceNode(std::string name, NodeConfig config);
};

class ReactiveFallbackNode final : public ReactiveNode {
 public:
  ReactiveFallbackNode(std::string name, NodeConfig config);
};

class ParallelNode final : public ControlNode {
 public:
  ParallelNode(std::string name, NodeConfig config);
  static PortsList providedPorts();
  std::string validate() const override;

  /// Threshold after resolving a negative count against the number of children.
  static int resolveThreshold(int count, std::size_t children);

 private:
  Status tick() override;
  void halt() override;
  void afterChildrenAttached() override;
  void clear();
  const TypedEntry<int>* success_count_ = nullptr;
  const TypedEntry<int>* failure_count_ = nullptr;
  std::vector<Status> done_;  // per child: Idle while unfinished, else its final status
  int successes_ = 0;
  int failures_ = 0;
};

}  // namespace bt
