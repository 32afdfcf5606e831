#include "tasks/wiping/nodes.hpp"

#include "bt/leaf_nodes.hpp"
#include "tasks/context_node.hpp"

namespace tasks::wiping {
namespace {

template <class Base>
using WipingNode = ContextNode<Base, WipingContext>;

bt::Status toStatus(SkillStatus s) {
  switch (s) {
    case SkillStatus::Running: return bt::Status::Running;
    case SkillStatus::Success: return bt::Status::Success;
    case SkillStatus::Failure: return bt::Status::Failure;
    case SkillStatus::Idle: break;
  }
  return bt::Status::Failure;  // nothing is running: whatever was asked for did not happen
}

class TableClean final : public WipingNode<bt::ConditionNode> {
 public:
  using ContextNode::ContextNode;

 private:
  bt::Status tick() override {
    const WipingContext& c = ctx();
    const auto& setup = c.controller->setup();
    const auto& parts = *c.perceived_parts_m;
    return partsInEndZone(setup.frame, setup.scene, parts) == static_cast<int>(parts.size()) ? bt::Status::Success
                                                                                             : bt::Status::Failure;
  }
};

class PlanStroke final : public WipingNode<bt::SyncActionNode> {
 public:
  using ContextNode::ContextNode;
  static bt::PortsList providedPorts() {
    return {bt::OutputPort<Eigen::Vector2d>("start", "{stroke_start}", "pad centre where the stroke lands (x;y, m)"),
            bt::OutputPort<Eigen::Vector2d>("end", "{stroke_end}", "pad centre where the stroke ends (x;y, m)")};
  }

 private:
  bt::Status onTick() override {
    const WipingContext& c = ctx();
    const auto& setup = c.controller->setup();
    const StrokePlan plan = planStroke(setup.frame, setup.scene, c.cleaning, *c.perceived_parts_m);
    if (!plan.valid) return bt::Status::Failure;
    setOutput("start", plan.start_xy_m);
    setOutput("end", plan.end_xy_m);
    return bt::Status::Success;
  }
};

/// A displacement skill (1 or 2): started once, polled until the controller says it ended.
class MoveAction : public WipingNode<bt::StatefulActionNode> {
 public:
  using ContextNode::ContextNode;

 protected:
  virtual void start(WipingController& controller) = 0;

 private:
  bt::Status onStart() override {
    start(*ctx().controller);
    return bt::Status::Running;
  }
  bt::Status onRunning() override { return toStatus(ctx().controller->moveStatus()); }
  void onHalted() override { ctx().controller->hold(); }
};

class TransferToStroke final : public MoveAction {
 public:
  using MoveAction::MoveAction;
  static bt::PortsList providedPorts() {
    return {bt::InputPort<Eigen::Vector2d>("goal", "stroke start (x;y, m); reached at hover height")};
  }

 private:
  void start(WipingController& controller) override { controller.startTransfer(getInput<Eigen::Vector2d>("goal")); }
};

/// Perception picks a landing point on the track free of parts.
class ReturnToTrack final : public MoveAction {
 public:
  using MoveAction::MoveAction;

 private:
  void start(WipingController& controller) override {
    controller.startReturnToTrack(*ctx().perceived_parts_m);
  }
};

class LeaveTable final : public MoveAction {
 public:
  using MoveAction::MoveAction;

 private:
  void start(WipingController& controller) override { controller.startLeave(); }
};

class OnTrack final : public WipingNode<bt::ConditionNode> {
 public:
  using ContextNode::ContextNode;

 private:
  bt::Status tick() override {
    const WipingController& c = *ctx().controller;
    return c.trackDeviation_m() <= c.setup().recovery.deviation_threshold_m ? bt::Status::Success
                                                                            : bt::Status::Failure;
  }
};

class Wipe final : public WipingNode<bt::StatefulActionNode> {
 public:
  using ContextNode::ContextNode;
  static bt::PortsList providedPorts() {
    return {bt::InputPort<Eigen::Vector2d>("start", "pad centre where the stroke lands (x;y, m)"),
            bt::InputPort<Eigen::Vector2d>("end", "pad centre where the stroke ends (x;y, m)")};
  }

 private:
  bt::Status onStart() override {
    ctx().controller->startStroke(getInput<Eigen::Vector2d>("start"), getInput<Eigen::Vector2d>("end"));
    return bt::Status::Running;
  }
  bt::Status onRunning() override { return toStatus(ctx().controller->strokeStatus()); }
  void onHalted() override { ctx().controller->pauseStroke(); }
};

}  // namespace

void registerWipingNodes(bt::Factory& factory, WipingContext* context) {
  factory.registerNodeType<TableClean>("TableClean", context);
  factory.registerNodeType<PlanStroke>("PlanStroke", context);
  factory.registerNodeType<TransferToStroke>("TransferToStroke", context);
  factory.registerNodeType<OnTrack>("OnTrack", context);
  factory.registerNodeType<Wipe>("Wipe", context);
  factory.registerNodeType<ReturnToTrack>("ReturnToTrack", context);
  factory.registerNodeType<LeaveTable>("LeaveTable", context);
}

}  // namespace tasks::wiping
