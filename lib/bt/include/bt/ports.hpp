#pragma once
// Port declarations: each node type lists its ports once, in a static providedPorts(), as in
// BehaviorTree.CPP. The tree builder checks every XML attribute against this list and binds it.
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <typeinfo>
#include <vector>

#include "bt/entry.hpp"

namespace bt {

enum class PortDirection { Input, Output, InOut };

struct PortInfo {
  std::string name;
  PortDirection direction = PortDirection::Input;
  const std::type_info* type = nullptr;
  std::string type_name;
  std::string description;
  bool literal_allowed = false;  ///< the type has a text form (bt::Convert<T>)
  /// Used when the XML omits the port: a typed value or a "{key}" text. Neither: the port is required.
  std::shared_ptr<const Entry> default_value;
  std::optional<std::string> default_text;
  std::function<std::unique_ptr<Entry>()> make_entry;  ///< an unwritten entry of the port's type
  /// The XML text is kept as it is, "{key}" included, for nodes that resolve it themselves
  /// (SetBlackboard's value, Switch's variable): a std::string literal, never a blackboard binding.
  bool raw_text = false;
  /// The XML text is a script, parsed when the tree is built (Node::scriptPort).
  bool script = false;
};

using PortsList = std::vector<PortInfo>;

namespace detail {
template <class T>
PortInfo makePort(PortDirection direction, std::string name, std::string description) {
  PortInfo p;
  p.name = std::move(name);
  p.direction = direction;
  p.type = &typeid(T);
  p.type_name = Convert<T>::name();
  p.description = std::move(description);
  p.literal_allowed = Convert<T>::kFromText;
  p.make_entry = [] { return std::make_unique<TypedEntry<T>>(); };
  return p;
}
}  // namespace detail

template <class T>
PortInfo InputPort(std::string name, std::string description = {}) {
  return detail::makePort<T>(PortDirection::Input, std::move(name), std::move(description));
}
template <class T>
PortInfo InputPort(std::string name, const T& default_value, std::string description) {
  PortInfo p = detail::makePort<T>(PortDirection::Input, std::move(name), std::move(description));
  p.default_value = std::make_shared<const TypedEntry<T>>(default_value);
  return p;
}
template <class T>
PortInfo OutputPort(std::string name, std::string description = {}) {
  return detail::makePort<T>(PortDirection::Output, std::move(name), std::move(description));
}
/// An output port written to `{key}` unless the XML says otherwise, e.g. OutputPort<double>("f", "{force}", "").
template <class T>
PortInfo OutputPort(std::string name, std::string default_key, std::string description) {
  PortInfo p = detail::makePort<T>(PortDirection::Output, std::move(name), std::move(description));
  p.default_text = std::move(default_key);
  return p;
}
/// A std::string input whose text the node interprets itself (see PortInfo::raw_text).
inline PortInfo TextPort(std::string name, std::optional<std::string> default_text, std::string description) {
  PortInfo p = detail::makePort<std::string>(PortDirection::Input, std::move(name), std::move(description));
  p.raw_text = true;
  p.default_text = std::move(default_text);
  return p;
}
/// A script (Script's code, Precondition's if).
inline PortInfo ScriptPort(std::string name, std::string description) {
  PortInfo p = TextPort(std::move(name), std::nullopt, std::move(description));
  p.script = true;
  return p;
}

template <class T>
PortInfo BidirectionalPort(std::string name, std::string description = {}) {
  return detail::makePort<T>(PortDirection::InOut, std::move(name), std::move(description));
}

}  // namespace bt
