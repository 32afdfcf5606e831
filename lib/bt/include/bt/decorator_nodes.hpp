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
#include <string>

#include "bt/node.hpp"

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
