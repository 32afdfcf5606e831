#include "tasks/peg_ring/nodes.hpp"

#include "tasks/context_node.hpp"

namespace tasks::peg_ring {
namespace {

using bt::Status;

template <class Base>
using PegRingNode = ContextNode<Base, PegRingContext>;

class AtApproachPose final : public PegRingNode<bt::ConditionNode> {
 public:
  using ContextNode::ContextNode;

 private:
  Status tick() override { return ctx().atApproachPoint() ? Status::Success : Status::Failure; }
};

/// A stateful action that runs one motion of the context to its end.
class MotionAction : public PegRingNode<bt::StatefulActionNode> {
 public:
  using ContextNode::ContextNode;

 protected:
  void onHalted() override { ctx().stopMotion(); }
};

class MoveToApproach final : public MotionAction {
 public:
  using MotionAction::MotionAction;

 private:
  Status onStart() override {
    ctx().startTransfer();
    return Status::Running;
  }
  Status onRunning() override { return ctx().motionFinished() ? Status::Success : Status::Running; }
};

class Insert final : public MotionAction {
 public:
  using MotionAction::MotionAction;

 private:
  Status onStart() override {
    ctx().startDescent();
    return Status::Running;
  }
  // A descent that ends without contact concludes here; a contact is WatchForce's to conclude.
  Status onRunning() override {
    return ctx().updateDescent() == DescentState::ConcludedNoContact ? Status::Success : Status::Running;
  }
};

class WatchForce final : public MotionAction {
 public:
  using MotionAction::MotionAction;

 private:
  Status onStart() override { return onRunning(); }
  Status onRunning() override {
    return ctx().updateDescent() == DescentState::ConcludedContact ? Status::Success : Status::Running;
  }
  void onHalted() override {}  // the motion belongs to Insert
};

class InsertionSucceeded final : public PegRingNode<bt::ConditionNode> {
 public:
  using ContextNode::ContextNode;

 private:
  // Ticked once per concluded descent (the Sequence keeps its place): the attempt is recorded here.
  Status tick() override { return ctx().concludeAttempt() ? Status::Success : Status::Failure; }
};

class PredictAndRealign final : public MotionAction {
 public:
  using MotionAction::MotionAction;

 private:
  Status onStart() override {
    ctx().startRetract();
    ctx().realign();
    return Status::Running;
  }
  Status onRunning() override { return ctx().motionFinished() ? Status::Failure : Status::Running; }
};

/// After a success, with policy.relabel located_centre: four guarded moves against the hole's wall locate its
/// centre for the labels (context.hpp, LocateSpec). Otherwise Success at once, in the same tick, so a run
/// without the option steps exactly as before. A failed locate is Success too: the insertion succeeded, and
/// the labels fall back to the paper's p*.
class LocateCentre final : public MotionAction {
 public:
  using MotionAction::MotionAction;

 private:
  Status onStart() override {
    if (!ctx().locatesCentre()) return Status::Success;
    ctx().startLocate();
    return onRunning();
  }
  Status onRunning() override {
    return ctx().updateLocate() == PegRingContext::LocateState::Running ? Status::Running : Status::Success;
  }
};

class PlaceAndRetract final : public MotionAction {
 public:
  using MotionAction::MotionAction;

 private:
  Status onStart() override {
    ctx().startRetract();
    return Status::Running;
  }
  Status onRunning() override { return ctx().motionFinished() ? Status::Success : Status::Running; }
};

}  // namespace

void registerPegRingNodes(bt::Factory& factory, PegRingContext* context) {
  factory.registerNodeType<AtApproachPose>("AtApproachPose", context);
  factory.registerNodeType<MoveToApproach>("MoveToApproach", context);
  factory.registerNodeType<Insert>("Insert", context);
  factory.registerNodeType<WatchForce>("WatchForce", context);
  factory.registerNodeType<InsertionSucceeded>("InsertionSucceeded", context);
  factory.registerNodeType<PredictAndRealign>("PredictAndRealign", context);
  factory.registerNodeType<LocateCentre>("LocateCentre", context);
  factory.registerNodeType<PlaceAndRetract>("PlaceAndRetract", context);
}

}  // namespace tasks::peg_ring
