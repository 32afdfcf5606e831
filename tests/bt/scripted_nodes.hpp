#pragma once
// Test leaves whose results a test scripts tick by tick, and which log what the engine did to them.
#include <deque>
#include <functional>
#include <memory>
#include <map>
#include <string>
#include <vector>

#include "bt/bt.hpp"

namespace bt_test {

/// Register "Act" (stateful action) and "Cond" (condition); nodes are told apart by their name attribute.
/// A leaf returns the front of script[name] if any (popping it), else steady[name] (default: Running for
/// actions, Success for conditions).
struct Script {
  std::map<std::string, std::deque<bt::Status>> script;
  std::map<std::string, bt::Status> steady;
  std::vector<std::string> events;  // "start:a", "run:a", "halt:a", "check:c"

  bt::Status next(const std::string& name, bt::Status fallback) {
    auto& q = script[name];
    if (!q.empty()) {
      const bt::Status s = q.front();
      q.pop_front();
      return s;
    }
    const auto it = steady.find(name);
    return it == steady.end() ? fallback : it->second;
  }
  int count(const std::string& event) const {
    int n = 0;
    for (const auto& e : events) n += e == event ? 1 : 0;
    return n;
  }
  /// Index of the first occurrence of `event` at or after `from`, or -1.
  int indexOf(const std::string& event, std::size_t from = 0) const {
    for (std::size_t i = from; i < events.size(); ++i)
      if (events[i] == event) return static_cast<int>(i);
    return -1;
  }
};

class ScriptedAction final : public bt::StatefulActionNode {
 public:
  ScriptedAction(const std::string& name, const bt::NodeConfig& config, Script& s)
      : bt::StatefulActionNode(name, config), s_(s) {}

 private:
  bt::Status onStart() override {
    s_.events.push_back("start:" + name());
    return s_.next(name(), bt::Status::Running);
  }
  bt::Status onRunning() override {
    s_.events.push_back("run:" + name());
    return s_.next(name(), bt::Status::Running);
  }
  void onHalted() override { s_.events.push_back("halt:" + name()); }
  Script& s_;
};

class ScriptedCondition final : public bt::ConditionNode {
 public:
  ScriptedCondition(const std::string& name, const bt::NodeConfig& config, Script& s)
      : bt::ConditionNode(name, config), s_(s) {}

 private:
  bt::Status tick() override {
    s_.events.push_back("check:" + name());
    return s_.next(name(), bt::Status::Success);
  }
  Script& s_;
};

inline void registerScripted(bt::Factory& f, Script& s) {
  f.registerNodeType<ScriptedAction>("Act", std::ref(s));
  f.registerNodeType<ScriptedCondition>("Cond", std::ref(s));
}

/// Wraps one tree body in the v4 envelope.
inline std::string xmlTree(const std::string& body) {
  return R"(<root BTCPP_format="4" main_tree_to_execute="Main"><BehaviorTree ID="Main">)" + body +
         "</BehaviorTree></root>";
}

/// A factory with the scripted test nodes registered, and the script they follow.
struct Fixture {
  Script script;
  bt::Factory factory;
  Fixture() { registerScripted(factory, script); }
  bt::Tree make(const std::string& body) { return factory.createTreeFromText(xmlTree(body), "t.xml"); }
};

inline const char* letter(bt::Status s) {
  switch (s) {
    case bt::Status::Success: return "S";
    case bt::Status::Failure: return "F";
    case bt::Status::Running: return "R";
    default: return "I";
  }
}

/// A row of child statuses as letters ("SFR"), for test messages.
inline std::string describe(const std::vector<bt::Status>& kids) {
  std::string s;
  for (bt::Status k : kids) s += letter(k);
  return s;
}

}  // namespace bt_test
