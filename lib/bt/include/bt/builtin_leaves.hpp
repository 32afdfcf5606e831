#pragma once
// Leaf nodes of BehaviorTree.CPP v4 besides AlwaysSuccess/AlwaysFailure.
//
//  Script            runs the script `code`; Success.
//  ScriptCondition   Success if the script `code` holds, else Failure.
//  SetBlackboard     writes `value` (a literal or a {key} to copy) to the entry `output_key`; Success.
//  UnsetBlackboard   makes the entry `key` unwritten (reads fail until it is written again); Success.
//  Sleep             Running until msec of tree time passed since it started, then Success.
//  WasEntryUpdated   Success if `entry` was written since this node last looked, else Failure.
#include <memory>
#include <string>

#include "bt/leaf_nodes.hpp"
#include "bt/script.hpp"

namespace bt {

class ScriptNode final : public SyncActionNode {
 public:
  using SyncActionNode::SyncActionNode;
  static PortsList providedPorts() { return {ScriptPort("code", "the script to run")}; }

 private:
  Status onTick() override;
  void afterChildrenAttached() override { code_ = &scriptPort("code"); }
  script::Program* code_ = nullptr;
};

class ScriptConditionNode final : public ConditionNode {
 public:
  using ConditionNode::ConditionNode;
  static PortsList providedPorts() { return {ScriptPort("code", "the condition")}; }

 private:
  Status tick() override;
  void afterChildrenAttached() override { code_ = &scriptPort("code"); }
  script::Program* code_ = nullptr;
};

class SetBlackboardNode final : public SyncActionNode {
 public:
  using SyncActionNode::SyncActionNode;
  static PortsList providedPorts();
  std::string validate() const override { return problem_; }

 private:
  Status onTick() override;
  void afterChildrenAttached() override;
  std::string key_, source_key_;
  Entry* target_ = nullptr;
  const Entry* source_ = nullptr;  // value="{key}"
  std::unique_ptr<Entry> literal_;  // value="text", parsed once into the target's type
  std::string problem_;
};

class UnsetBlackboardNode final : public SyncActionNode {
 public:
  using SyncActionNode::SyncActionNode;
  static PortsList providedPorts();

 private:
  Status onTick() override;
  void afterChildrenAttached() override;
  std::string key_;
  Entry* entry_ = nullptr;
};

class SleepNode final : public StatefulActionNode {
 public:
  using StatefulActionNode::StatefulActionNode;
  static PortsList providedPorts();
  std::string validate() const override;

 private:
  Status onStart() override;
  Status onRunning() override;
  void onHalted() override {}
  void afterChildrenAttached() override { msec_ = &inputStorage<int>("msec"); }
  const TypedEntry<int>* msec_ = nullptr;
  double until_s_ = 0.0;
};

class WasEntryUpdatedNode final : public SyncActionNode {
 public:
  using SyncActionNode::SyncActionNode;
  static PortsList providedPorts();

 private:
  Status onTick() override;
  void afterChildrenAttached() override;
  std::string key_;
  const Entry* entry_ = nullptr;
  std::uint64_t seen_ = 0;
};

}  // namespace bt
