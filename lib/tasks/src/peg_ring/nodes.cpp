#include "tasks/peg_ring/nodes.hpp"

#include <stdexcept>

namespace tasks::peg_ring {
namespace {

using bt::Status;

PegRingContext& need(PegRingContext* c, const std::string& path) {
  if (c == nullptr) throw std::logic_error(path + ": peg-ring node ticked without a task context");
  return *c;
}

class AtApproachPose final : public bt::ConditionNode {
 public:
  AtApproachPose(const std::string& name, const bt::NodeConfig& config, PegRingContext* c)
      : ConditionNode(name, config), c_(c) {}

 private:
  Status tick() override { return need(c_, path()).atApproachPoint() ? Status::Success : Status::Failure; }
  PegRingContext* c_;
};

/// A stateful action that runs one motion of the context to its end.
class MotionAction : public bt::StatefulActionNode {
 public:
  MotionAction(const std::string& name, const bt::NodeConfig& config, PegRingContext* c)
      : StatefulActionNode(name, config), c_(c) {}

 protected:
  PegRingContext& ctx() { return need(c_, path()); }
  void onHalted() override { ctx().stopMotion(); }

 private:
  PegRingContext* c_;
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

class InsertionSucceeded final : public bt::ConditionNode {
 public:
  InsertionSucceeded(const std::string& name, const bt::NodeConfig& config, PegRingContext* c)
      : ConditionNode(name, config), c_(c) {}

 private:
  // Ticked once per concluded descent (the Sequence keeps its place): the attempt is recorded here.
  Status tick() override { return need(c_, path()).concludeAttempt() ? Status::Success : Status::Failure; }
  PegRingContext* c_;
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

template <class T>
void add(bt::Factory& f, const std::string& id, PegRingContext* c) {
  f.registerManifest({id, bt::detail::categoryOf<T>(), {},
                      [c](const std::string& name, const bt::NodeConfig& config) -> std::unique_ptr<bt::Node> {
                        return std::make_unique<T>(name, config, c);
                      }});
}

}  // namespace

void registerPegRingNodes(bt::Factory& factory, PegRingContext* context) {
  add<AtApproachPose>(factory, "AtApproachPose", context);
  add<MoveToApproach>(factory, "MoveToApproach", context);
  add<Insert>(factory, "Insert", context);
  add<WatchForce>(factory, "WatchForce", context);
  add<InsertionSucceeded>(factory, "InsertionSucceeded", context);
  add<PredictAndRealign>(factory, "PredictAndRealign", context);
  add<PlaceAndRetract>(factory, "PlaceAndRetract", context);
}

}  // namespace tasks::peg_ring
