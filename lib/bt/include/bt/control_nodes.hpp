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
//  AsyncSequence/AsyncFallback  Sequence/Fallback that return Running after each child that finished within
//                     the tick (one child per tick, so a reactive parent can interrupt between them).
//  ParallelAll        ticks every unfinished child until all finished; Failure if max_failures of them failed.
//  IfThenElse         child 0 decides: Success -> child 1, Failure -> child 2 (or Failure without one).
//  WhileDoElse        IfThenElse that re-checks child 0 every tick, halting the branch it leaves.
//  Switch2..Switch6   ticks the child whose case_i equals `variable` (the last child if none does).
//  TryCatch           children 0..N-2 as a Sequence; on a Failure, the last child runs, then Failure.
// A child returning Skipped is passed over; a node all of whose children were skipped returns Skipped.
#include <cstddef>
#include <string>
#include <vector>

#include "bt/node.hpp"
#include "bt/script.hpp"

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
  /// `async`: return Running after a child that finished within the tick, if more children follow.
  OrderedNode(std::string name, NodeConfig config, Status stop_on, bool keep_position, bool async = false)
      : ControlNode(std::move(name), std::move(config)), stop_on_(stop_on), keep_position_(keep_position), async_(async) {}

 private:
  Status tick() final;
  void halt() final;
  template <bool kAsync>
  Status run();
  Status stop_on_;
  bool keep_position_;
  bool async_;
  std::size_t current_ = 0;
  std::size_t skipped_ = 0;
};

class AsyncSequenceNode final : public OrderedNode {
 public:
  AsyncSequenceNode(std::string name, NodeConfig config);
};

class AsyncFallbackNode final : public OrderedNode {
 public:
  AsyncFallbackNode(std::string name, NodeConfig config);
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

class ParallelAllNode final : public ControlNode {
 public:
  using ControlNode::ControlNode;
  static PortsList providedPorts();
  std::string validate() const override;

 private:
  Status tick() override;
  void halt() override;
  void afterChildrenAttached() override;
  const TypedEntry<int>* max_failures_ = nullptr;
  std::vector<bool> done_;
  std::size_t finished_ = 0;
  int failures_ = 0;
};

class IfThenElseNode final : public ControlNode {
 public:
  using ControlNode::ControlNode;
  std::string validate() const override;

 private:
  Status tick() override;
  void halt() override;
  std::size_t branch_ = 0;  // 0: the condition runs; else the branch chosen
};

class WhileDoElseNode final : public ControlNode {
 public:
  using ControlNode::ControlNode;
  std::string validate() const override;

 private:
  Status tick() override;
};

/// A `variable` or `case_i` text: a literal, or "{key}" read from the blackboard when ticked.
struct TextOrEntry {
  std::string text;
  bool has_number = false;  ///< `text` read as a number (or an enum name)
  double number = 0.0;
  std::string key;
  const Entry* entry = nullptr;
};

/// Switch2 ... Switch6: N cases, N + 1 children (the last is the default).
class SwitchNode final : public ControlNode {
 public:
  SwitchNode(std::string name, NodeConfig config, int cases);
  static PortsList portsFor(int cases);
  std::string validate() const override;

 private:
  Status tick() override;
  void halt() override;
  void afterChildrenAttached() override;
  bool matches(const TextOrEntry& c) const;
  int cases_;
  TextOrEntry variable_;
  std::vector<TextOrEntry> case_;
  int running_ = -1;
};

class TryCatchNode final : public ControlNode {
 public:
  using ControlNode::ControlNode;
  static PortsList providedPorts();
  std::string validate() const override;

 private:
  Status tick() override;
  void halt() override;
  std::size_t current_ = 0;
  std::size_t skipped_ = 0;
  bool in_catch_ = false;
};

}  // namespace bt
