// SetBlackboard, UnsetBlackboard, WasEntryUpdated: leaves that act on a blackboard entry named in the XML.
#include "bt/builtin_leaves.hpp"

namespace bt {
namespace {

/// "key" and "{key}" both name the entry `key`.
std::string keyOf(std::string text, bool* braced = nullptr) {
  const bool b = text.size() >= 2 && text.front() == '{' && text.back() == '}';
  if (braced != nullptr) *braced = b;
  return b ? text.substr(1, text.size() - 2) : text;
}

}  // namespace

PortsList SetBlackboardNode::providedPorts() {
  return {TextPort("value", std::nullopt, "a literal, or a {key} whose value is copied"),
          TextPort("output_key", std::nullopt, "the entry written, as key or {key}")};
}

// Resolved once the tree is built: the target's type (declared by the ports that use it) decides how the
// literal is read. An entry no port declares is created as a string (as BehaviorTree.CPP does), or with
// the type of the entry copied.
void SetBlackboardNode::afterChildrenAttached() {
  key_ = keyOf(getInput<std::string>("output_key"));
  bool braced = false;
  const std::string value = getInput<std::string>("value");
  const std::string source = keyOf(value, &braced);
  if (key_.empty()) {
    problem_ = "output_key is empty";
    return;
  }
  if (braced) {
    source_key_ = source;
    source_ = blackboard().find(source);
  }
  target_ = blackboard().find(key_);
  try {
    if (target_ == nullptr && source_ != nullptr)
      target_ = &blackboard().getOrCreate(key_, [this] { auto e = source_->clone(); e->markUnwritten(); return e; });
    if (target_ == nullptr && !braced)
      target_ = &blackboard().getOrCreate(key_, [] { return std::make_unique<TypedEntry<std::string>>(); });
  } catch (const LogicError& e) {
    problem_ = e.what();
    return;
  }
  if (braced) {
    if (source_ != nullptr && target_ != nullptr && source_->type() != target_->type())
      problem_ = "value {" + source + "} holds " + source_->typeName() + ", but '" + key_ + "' holds " + target_->typeName();
    return;
  }
  literal_ = target_->clone();
  if (!literal_->assignFromText(value)) problem_ = "'" + value + "' is not a " + target_->typeName() + " (entry '" + key_ + "')";
}

Status SetBlackboardNode::onTick() {
  if (source_ == nullptr && !source_key_.empty()) {
    source_ = blackboard().find(source_key_);
    if (source_ == nullptr) badInput("no blackboard entry '" + source_key_ + "' to copy");
  }
  if (target_ == nullptr) target_ = &blackboard().getOrCreate(key_, [this] { auto e = source_->clone(); e->markUnwritten(); return e; });
  const Entry& from = literal_ ? *literal_ : *source_;
  if (!from.written()) badInput("blackboard entry '" + source_key_ + "' is read before it was written");
  if (!target_->assign(from)) badInput("'" + key_ + "' holds " + target_->typeName() + ", the value is " + from.typeName());
  return Status::Success;
}

PortsList UnsetBlackboardNode::providedPorts() {
  return {TextPort("key", std::nullopt, "the entry to clear, as key or {key}")};
}

void UnsetBlackboardNode::afterChildrenAttached() {
  key_ = keyOf(getInput<std::string>("key"));
  entry_ = blackboard().find(key_);
}

// Entries keep their address for the nodes bound to them, so "removing" one leaves it typed but unwritten.
Status UnsetBlackboardNode::onTick() {
  if (entry_ == nullptr) entry_ = blackboard().find(key_);
  if (entry_ != nullptr) entry_->markUnwritten();
  return Status::Success;
}

PortsList WasEntryUpdatedNode::providedPorts() {
  return {TextPort("entry", std::nullopt, "the entry watched, as key or {key}")};
}

void WasEntryUpdatedNode::afterChildrenAttached() {
  key_ = keyOf(getInput<std::string>("entry"));
  entry_ = blackboard().find(key_);
}

Status WasEntryUpdatedNode::onTick() {
  if (entry_ == nullptr) entry_ = blackboard().find(key_);
  if (entry_ == nullptr || entry_->version() == seen_) return Status::Failure;
  seen_ = entry_->version();
  return Status::Success;
}

}  // namespace bt
