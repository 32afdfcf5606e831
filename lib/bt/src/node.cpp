#include "bt/node.hpp"

namespace bt {

void TreeContext::flushPreemptions() {
  // Innermost first: the halted subtrees are disjoint, so the order only matters to observers.
  for (auto it = preempted.rbegin(); it != preempted.rend(); ++it) (*it)->haltNode();
  preempted.clear();
}

Node::Node(std::string name, NodeConfig config, NodeCategory category)
    : name_(std::move(name)), config_(std::move(config)), category_(category) {}

Node::~Node() = default;

Status Node::executeTick() {
  ++counts_.ticks;
  const Status result = tick();
  switch (result) {
    case Status::Success: ++counts_.successes; break;
    case Status::Failure: ++counts_.failures; break;
    case Status::Running:
      if (category_ == NodeCategory::Condition)
        throw LogicError(path() + ": a Condition returned RUNNING (conditions return SUCCESS or FAILURE)");
      break;
    case Status::Skipped: return result;  // stays Idle: the parent treats it as absent
    case Status::Idle: throw LogicError(path() + ": tick() returned IDLE");
  }
  setStatus(result);
  return result;
}

void Node::haltNode() {
  if (status_ == Status::Running) halt();
  setStatus(Status::Idle);
}

void Node::haltChildren(std::size_t first) {
  for (std::size_t i = first; i < children_.size(); ++i) children_[i]->haltNode();
}

void Node::setStatus(Status status) {
  if (status == status_) return;
  const Status from = status_;
  status_ = status;
  for (TreeObserver* observer : config_.context->observers) observer->onTransition(*this, from, status);
}

const PortBinding* Node::findPort(std::string_view port) const noexcept {
  for (const PortBinding& b : config_.ports)
    if (b.name == port) return &b;
  return nullptr;
}

const PortBinding& Node::binding(std::string_view port, const std::type_info& type) const {
  const PortBinding* b = findPort(port);
  if (b == nullptr) throw LogicError(path() + ": no port '" + std::string(port) + "' declared");
  if (*b->type != type)
    throw LogicError(path() + ": port '" + b->name + "' is declared " + b->type_name + ", read with another type");
  return *b;
}

const Entry& Node::inputEntry(std::string_view port, const std::type_info& type) const {
  const PortBinding& b = binding(port, type);
  if (b.direction == PortDirection::Output)
    throw LogicError(path() + ": port '" + b.name + "' is an output port, not an input");
  if (!b.entry->written())
    throw LogicError(path() + ": port '" + b.name + "' reads blackboard entry '" + b.key + "' before it was written");
  return *b.entry;
}

void Node::unwrittenPort(const char* port) const {
  const PortBinding* b = findPort(port);
  throw LogicError(path() + ": port '" + port + "' reads blackboard entry '" + (b ? b->key : "") +
                   "' before it was written");
}

Entry& Node::outputEntry(std::string_view port, const std::type_info& type) {
  const PortBinding& b = binding(port, type);
  if (b.direction == PortDirection::Input)
    throw LogicError(path() + ": port '" + b.name + "' is an input port, not an output");
  return *b.entry;
}

}  // namespace bt
