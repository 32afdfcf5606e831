#include "bt/node.hpp"

#include "bt/script.hpp"
#include "common/input_error.hpp"

namespace bt {

void TreeContext::flushPreemptions() {
  // Innermost first: the halted subtrees are disjoint, so the order only matters to observers.
  for (auto it = preempted.rbegin(); it != preempted.rend(); ++it) (*it)->haltNode();
  preempted.clear();
}

Node::Node(std::string name, NodeConfig config, NodeCategory category)
    : category_(category), name_(std::move(name)), config_(std::move(config)) {}

Node::~Node() = default;

Status Node::recordUnusual(Status result) {
  switch (result) {
    case Status::Running:
      throw LogicError(path() + ": a Condition returned RUNNING (conditions return SUCCESS or FAILURE)");
    case Status::Skipped:
      // Idle again (a control node set itself Running before finding every child skipped): the parent
      // treats the node as absent.
      setStatus(Status::Idle);
      return result;
    default: throw LogicError(path() + ": tick() returned IDLE");
  }
}

// BehaviorTree.CPP v4: _failureIf, _successIf and _skipIf are checked only when the node starts (Idle), and
// decide instead of tick(); _while also while it runs, and halts it when false. Post-conditions run when
// the node finishes.
__attribute__((noinline)) Status Node::executeScriptedTick() {
  Status result = Status::Idle;
  for (int i = 0; i < NodeScripts::kPreCount && result == Status::Idle; ++i) {
    script::Program* pre = scripts_->pre[i].get();
    if (pre == nullptr) continue;
    if (status_ == Status::Idle) {
      const bool holds = pre->evaluateBool();
      if (i == NodeScripts::While) {
        if (!holds) result = Status::Skipped;
      } else if (holds) {
        result = i == NodeScripts::FailureIf ? Status::Failure : i == NodeScripts::SuccessIf ? Status::Success
                                                                                             : Status::Skipped;
      }
    } else if (status_ == Status::Running && i == NodeScripts::While && !pre->evaluateBool()) {
      haltNode();
      result = Status::Skipped;
    }
  }
  if (result == Status::Idle) result = tick();
  if (isCompleted(result)) {
    if (script::Program* p = scripts_->post[result == Status::Success ? NodeScripts::OnSuccess : NodeScripts::OnFailure].get())
      p->evaluate();
    if (script::Program* p = scripts_->post[NodeScripts::Always].get()) p->evaluate();
  }
  return record(result);
}


void Node::haltNode() {
  if (status_ == Status::Running) {
    halt();
    if (scripts_ != nullptr)
      if (script::Program* p = scripts_->post[NodeScripts::OnHalted].get()) p->evaluate();
  }
  setStatus(Status::Idle);
}

const std::map<std::string, int, std::less<>>& Node::enums() const {
  static const std::map<std::string, int, std::less<>> kNone;
  return config_.enums != nullptr ? *config_.enums : kNone;
}

script::Program& Node::scriptPort(std::string_view port) const {
  const PortBinding* b = findPort(port);
  if (b == nullptr || b->program == nullptr) throw LogicError(path() + ": no script port '" + std::string(port) + "'");
  return *b->program;
}

void Node::haltChildren(std::size_t first) {
  for (std::size_t i = first; i < children_.size(); ++i) children_[i]->haltNode();
}

void Node::notify(Status from, Status to) {
  for (TreeObserver* observer : config_.context->observers) observer->onTransition(*this, from, to);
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
  badInput("port '" + std::string(port) + "' reads blackboard entry '" + (b ? b->key : "") + "' before it was written");
}

void Node::badInput(const std::string& message) const {
  throw common::InputError({config_.source, config_.xml_line, 0, ""}, path() + ": " + message);
}

Entry& Node::outputEntry(std::string_view port, const std::type_info& type) {
  const PortBinding& b = binding(port, type);
  if (b.direction == PortDirection::Input)
    throw LogicError(path() + ": port '" + b.name + "' is an input port, not an output");
  return *b.entry;
}

}  // namespace bt
