#pragma once
// Decorators with BehaviorTree.CPP v4 names and semantics. Each has exactly one child.
//
//  Inverter              Success <-> Failure; Running passes through.
//  ForceSuccess/Failure  a finished child becomes Success (Failure); Running passes through.
//  RetryUntilSuccessful  re-ticks a failing child, in the same tick, up to num_attempts times (-1: forever).
//  Repeat                re-ticks a succeeding child, in the same tick, num_cycles times (-1: forever);
//                        a Failure ends it with Failure.
//  Timeout               Failure (child halted) once msec of tree time passed since the child started.
//  SubTree               the root of another <BehaviorTree>, with its own remapped blackboard.
//  KeepRunningUntilFailure  a child's Success becomes Running (the child restarts next tick); Failure ends it.
//  Delay                 waits delay_msec of tree time (Running), then ticks the child.
//  RunOnce               ticks the child until it finishes once; afterwards Skipped (then_skip) or its result.
//  LoopInt/Double/Bool/String  one element of `queue` per run of the child, written to `value`.
//  Precondition          ticks the child if the script `if` holds when it starts, else returns `else`.
//  SkipUnlessUpdated / WaitValueUpdate  tick the child only if `entry` was written since the last time;
//                        otherwise Skipped / Running.
// Skipped from the child passes through all of them.
#include <string>

#include <cstdint>
#include <vector>

#include "bt/node.hpp"
#include "bt/script.hpp"

namespace bt {

class DecoratorNode : public Node {
 public:
  DecoratorNode(std::string name, NodeConfig config, NodeCategory category = NodeCategory::Decorator)
      : Node(std::move(name), std::move(config), category) {}

 protected:
  Node& child() const { return *children()[0]; }
  void halt() override { resetChildren(); }
};

class InverterNode final : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;

 private:
  Status tick() override;
};

class ForceSuccessNode final : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;

 private:
  Status tick() override;
};

class ForceFailureNode final : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;

 private:
  Status tick() override;
};

class RetryNode final : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;
  static PortsList providedPorts();
  std::string validate() const override;

 private:
  Status tick() override;
  void halt() override;
  void afterChildrenAttached() override { num_attempts_ = &inputStorage<int>("num_attempts"); }
  const TypedEntry<int>* num_attempts_ = nullptr;
  int tries_ = 0;
};

class RepeatNode final : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;
  static PortsList providedPorts();
  std::string validate() const override;

 private:
  Status tick() override;
  void halt() override;
  void afterChildrenAttached() override { num_cycles_ = &inputStorage<int>("num_cycles"); }
  const TypedEntry<int>* num_cycles_ = nullptr;
  int cycles_ = 0;
};

class TimeoutNode final : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;
  static PortsList providedPorts();
  std::string validate() const override;

 private:
  Status tick() override;
  void halt() override;
  void afterChildrenAttached() override { msec_ = &inputStorage<int>("msec"); }
  const TypedEntry<int>* msec_ = nullptr;
  bool started_ = false;
  double start_s_ = 0.0;
};

class KeepRunningUntilFailureNode final : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;

 private:
  Status tick() override;
};

class DelayNode final : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;
  static PortsList providedPorts();
  std::string validate() const override;

 private:
  Status tick() override;
  void halt() override;
  void afterChildrenAttached() override { msec_ = &inputStorage<int>("delay_msec"); }
  const TypedEntry<int>* msec_ = nullptr;
  bool started_ = false;
  double start_s_ = 0.0;
};

class RunOnceNode final : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;
  static PortsList providedPorts();

 private:
  Status tick() override;
  void afterChildrenAttached() override { then_skip_ = &inputStorage<bool>("then_skip"); }
  const TypedEntry<bool>* then_skip_ = nullptr;
  bool done_ = false;
  Status result_ = Status::Idle;
};

/// LoopInt, LoopDouble, LoopBool, LoopString. Unlike BehaviorTree.CPP, a queue on the blackboard is read,
/// not consumed: each run starts again from its first element.
template <class T>
class LoopNode final : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;
  static PortsList providedPorts();

 private:
  Status tick() override;
  void halt() override;
  void afterChildrenAttached() override;
  const TypedEntry<std::vector<T>>* queue_ = nullptr;
  const TypedEntry<Status>* if_empty_ = nullptr;
  std::size_t next_ = 0;
  bool child_running_ = false;
};

class PreconditionNode final : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;
  static PortsList providedPorts();

 private:
  Status tick() override;
  void afterChildrenAttached() override;
  script::Program* if_ = nullptr;
  const TypedEntry<Status>* else_ = nullptr;
};

/// SkipUnlessUpdated (not_updated = Skipped) and WaitValueUpdate (not_updated = Running).
class EntryUpdatedNode final : public DecoratorNode {
 public:
  EntryUpdatedNode(std::string name, NodeConfig config, Status not_updated)
      : DecoratorNode(std::move(name), std::move(config)), not_updated_(not_updated) {}
  static PortsList providedPorts();

 private:
  Status tick() override;
  void halt() override;
  void afterChildrenAttached() override;
  Status not_updated_;
  std::string key_;
  const Entry* entry_ = nullptr;
  std::uint64_t seen_ = 0;
  bool child_running_ = false;
};

/// Built by the Factory for <SubTree ID="...">; its child is the subtree's root node.
class SubTreeNode final : public DecoratorNode {
 public:
  SubTreeNode(std::string name, NodeConfig config, std::string tree_id)
      : DecoratorNode(std::move(name), std::move(config), NodeCategory::SubTree), tree_id_(std::move(tree_id)) {}
  const std::string& treeId() const noexcept { return tree_id_; }

 private:
  Status tick() override;
  std::string tree_id_;
};

}  // namespace bt
