#include "bt/control_nodes.hpp"

namespace bt {

PortsList TryCatchNode::providedPorts() {
  return {InputPort<bool>("catch_on_halt", false, "also run the catch child when the node is halted")};
}

std::string TryCatchNode::validate() const {
  return children().size() >= 2 ? std::string() : "needs at least 2 children (the try children, then the catch one)";
}

Status TryCatchNode::tick() {
  const auto& kids = children();
  const std::size_t tries = kids.size() - 1;
  if (status() == Status::Idle) {
    skipped_ = 0;
    in_catch_ = false;
    setStatus(Status::Running);
  }
  if (!in_catch_) {
    while (current_ < tries) {
      const Status s = kids[current_]->executeTick();
      if (s == Status::Running) return s;
      if (s == Status::Failure) {
        resetChildren();
        current_ = 0;
        in_catch_ = true;
        break;
      }
      skipped_ += s == Status::Skipped ? 1 : 0;
      ++current_;
    }
    if (!in_catch_) {
      const bool all_skipped = skipped_ == tries;
      resetChildren();
      current_ = 0;
      skipped_ = 0;
      return all_skipped ? Status::Skipped : Status::Success;
    }
  }
  // The catch child runs to its end (its own status does not matter): the try block failed.
  if (kids.back()->executeTick() == Status::Running) return Status::Running;
  resetChildren();
  in_catch_ = false;
  return Status::Failure;
}

void TryCatchNode::halt() {
  const auto& kids = children();
  bool catch_on_halt = false;
  if (const PortBinding* b = findPort("catch_on_halt"); b != nullptr && b->entry->written())
    catch_on_halt = static_cast<const TypedEntry<bool>&>(*b->entry).value;
  // Cleanup on a halt, best effort: the catch child gets one tick, and is halted if it would run on.
  if (catch_on_halt && !in_catch_) {
    haltChildren(0);
    if (kids.back()->executeTick() == Status::Running) haltChild(kids.size() - 1);
  }
  current_ = 0;
  skipped_ = 0;
  in_catch_ = false;
  resetChildren();
}

}  // namespace bt
