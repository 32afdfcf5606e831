#include <charconv>
#include <cstring>

#include "bt/control_nodes.hpp"

namespace bt {
namespace {

bool blackboardKey(const std::string& text, std::string& key) {
  if (text.size() < 3 || text.front() != '{' || text.back() != '}') return false;
  key = text.substr(1, text.size() - 2);
  return true;
}

/// Allocation-free: std::from_chars, not strtod on a copy.
bool parseNumber(const std::string& text, double& out) {
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, out);
  return ec == std::errc() && ptr == end && !text.empty();
}

}  // namespace

SwitchNode::SwitchNode(std::string name, NodeConfig config, int cases)
    : ControlNode(std::move(name), std::move(config)), cases_(cases) {}

PortsList SwitchNode::portsFor(int cases) {
  PortsList ports{TextPort("variable", std::nullopt, "the value to match: a {key} or a literal")};
  for (int i = 1; i <= cases; ++i)
    ports.push_back(TextPort("case_" + std::to_string(i), std::nullopt, "ticks child " + std::to_string(i - 1) + " on a match"));
  return ports;
}

std::string SwitchNode::validate() const {
  if (children().size() != static_cast<std::size_t>(cases_) + 1)
    return "needs " + std::to_string(cases_ + 1) + " children (one per case, then the default), found " +
           std::to_string(children().size());
  return {};
}

void SwitchNode::afterChildrenAttached() {
  const auto resolve = [&](const std::string& port) {
    TextOrEntry t;
    t.text = getInput<std::string>(port);
    if (blackboardKey(t.text, t.key)) {
      t.entry = blackboard().find(t.key);  // else looked up when ticked: code may create it after the build
      return t;
    }
    if (const auto it = enums().find(t.text); it != enums().end()) t.has_number = true, t.number = it->second;
    else t.has_number = parseNumber(t.text, t.number);
    return t;
  };
  variable_ = resolve("variable");
  case_.clear();
  for (int i = 1; i <= cases_; ++i) case_.push_back(resolve("case_" + std::to_string(i)));
}

// Numbers (and enum names) compare as numbers, anything else as text: "3" matches 3.0, "RED" matches 2
// when RED = 2 is registered.
bool SwitchNode::matches(const TextOrEntry& c) const {
  const auto numberOf = [](const TextOrEntry& t, double& out) {
    if (t.entry == nullptr) return out = t.number, t.has_number;
    if (const std::string* s = t.entry->asString()) return parseNumber(*s, out);
    return t.entry->toNumber(out);
  };
  const auto textOf = [](const TextOrEntry& t) -> const std::string* {
    return t.entry == nullptr ? &t.text : t.entry->asString();
  };
  if (variable_.entry != nullptr && !variable_.entry->written())
    badInput("Switch reads blackboard entry '" + variable_.key + "' before it was written");
  double a = 0.0, b = 0.0;
  if (numberOf(variable_, a) && numberOf(c, b)) return a == b;
  const std::string* x = textOf(variable_);
  const std::string* y = textOf(c);
  return x != nullptr && y != nullptr && *x == *y;
}

Status SwitchNode::tick() {
  if (status() == Status::Idle) setStatus(Status::Running);
  const auto late = [&](TextOrEntry& t) {
    if (t.key.empty() || t.entry != nullptr) return;
    t.entry = blackboard().find(t.key);
    if (t.entry == nullptr) badInput("no blackboard entry '" + t.key + "'");
  };
  late(variable_);
  for (TextOrEntry& c : case_) late(c);
  int match = cases_;
  for (int i = 0; i < cases_; ++i)
    if (matches(case_[static_cast<std::size_t>(i)])) {
      match = i;
      break;
    }
  // The variable changed while a branch ran: stop that branch before starting the other.
  if (running_ >= 0 && running_ != match) haltChild(static_cast<std::size_t>(running_));
  const Status s = children()[static_cast<std::size_t>(match)]->executeTick();
  if (s == Status::Running) {
    running_ = match;
    return s;
  }
  resetChildren();
  running_ = -1;
  return s;
}

void SwitchNode::halt() {
  running_ = -1;
  resetChildren();
}

}  // namespace bt
