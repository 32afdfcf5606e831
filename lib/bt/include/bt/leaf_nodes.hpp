#pragma once
// Execution nodes (paper Table I): Condition (Success/Failure, never Running) and Action.
#include <functional>
#include <string>

#include "bt/node.hpp"

namespace bt {

/// Derive and override tick(); returning Running throws LogicError.
class ConditionNode : public Node {
 public:
  ConditionNode(std::string name, NodeConfig config) : Node(std::move(name), std::move(config), NodeCategory::Condition) {}
};

/// An action whose tick() may return Running; halt() is optional. Base of the other actions.
class ActionNode : public Node {
 public:
  ActionNode(std::string name, NodeConfig config) : Node(std::move(name), std::move(config), NodeCategory::Action) {}
};

/// An action that finishes within its tick: returning Running throws LogicError.
class SyncActionNode : public ActionNode {
 public:
  using ActionNode::ActionNode;

 private:
  Status tick() final;
  virtual Status onTick() = 0;
};

/// A long-running action (BehaviorTree.CPP's StatefulActionNode): onStart() on the tick that finds it
/// Idle, onRunning() while Running, onHalted() exactly once when a parent halts it while Running.
/// Before onStart(), running siblings that a reactive ancestor is leaving are halted (see README).
class StatefulActionNode : public ActionNode {
 public:
  using ActionNode::ActionNode;

 protected:
  virtual Status onStart() = 0;
  virtual Status onRunning() = 0;
  virtual void onHalted() = 0;

 private:
  Status tick() final;
  void halt() final { onHalted(); }
};

using TickFunction = std::function<Status(Node&)>;

/// Factory::registerSimpleCondition: a condition from a function.
class SimpleConditionNode final : public ConditionNode {
 public:
  SimpleConditionNode(std::string name, NodeConfig config, TickFunction fn)
      : ConditionNode(std::move(name), std::move(config)), fn_(std::move(fn)) {}

 private:
  Status tick() override { return fn_(*this); }
  TickFunction fn_;
};

/// Factory::registerSimpleAction: an action from a function, ticked while it returns Running.
class SimpleActionNode final : public ActionNode {
 public:
  SimpleActionNode(std::string name, NodeConfig config, TickFunction fn)
      : ActionNode(std::move(name), std::move(config)), fn_(std::move(fn)) {}

 private:
  Status tick() override { return fn_(*this); }
  TickFunction fn_;
};

}  // namespace bt
