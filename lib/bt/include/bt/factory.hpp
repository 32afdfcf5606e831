#pragma once
// The node registry and the BehaviorTree.CPP v4 XML reader.
//
//   bt::Factory factory;                      // built-in control nodes and decorators are registered
//   factory.registerNodeType<Insert>("Insert");   // Insert(const std::string&, const bt::NodeConfig&)
//   factory.registerNodeType<Place>("Place", &ctx);  // Place(const std::string&, const bt::NodeConfig&, Ctx*)
//   factory.registerSimpleCondition("Inserted", [](bt::Node& n) { ... });
//   bt::Tree tree = factory.createTreeFromFile("experiments/trees/peg_ring.xml");
//
// Everything wrong with a file is a common::InputError naming the file and the XML line.
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <type_traits>
#include <vector>

#include "bt/control_nodes.hpp"
#include "bt/decorator_nodes.hpp"
#include "bt/leaf_nodes.hpp"
#include "bt/script.hpp"
#include "bt/tree.hpp"

namespace bt {

using NodeBuilder = std::function<std::unique_ptr<Node>(const std::string& name, const NodeConfig& config)>;

/// What the Factory knows of a node type (the static description).
struct NodeManifest {
  std::string id;
  NodeCategory category = NodeCategory::Action;
  PortsList ports;
  NodeBuilder builder;
  std::string deprecated_use;  ///< a deprecated alias: the ID to use instead (a one-line warning when used)
};

namespace detail {
template <class T, class = void>
struct HasProvidedPorts : std::false_type {};
template <class T>
struct HasProvidedPorts<T, std::void_t<decltype(T::providedPorts())>> : std::true_type {};

template <class T>
constexpr NodeCategory categoryOf() {
  if constexpr (std::is_base_of_v<ConditionNode, T>) return NodeCategory::Condition;
  else if constexpr (std::is_base_of_v<ActionNode, T>) return NodeCategory::Action;
  else if constexpr (std::is_base_of_v<ControlNode, T>) return NodeCategory::Control;
  else if constexpr (std::is_base_of_v<DecoratorNode, T>) return NodeCategory::Decorator;
  else static_assert(sizeof(T) == 0, "derive from ConditionNode, ActionNode, ControlNode or DecoratorNode");
}
}  // namespace detail

class Factory {
 public:
  /// Registers the built-in nodes of BehaviorTree.CPP 4.10 (the list is in lib/bt/README.md).
  Factory();

  /// Registers node type T under `id`, as BehaviorTree.CPP v4 does: every instance is built as
  /// T(name, config, args...), with copies of `args` taken here (pass a pointer or std::ref to share an
  /// object; it must outlive the trees built). Ports come from a static T::providedPorts() if T has one.
  /// Throws std::logic_error if `id` is taken.
  template <class T, class... Args>
  void registerNodeType(const std::string& id, Args... args) {
    static_assert(std::is_constructible_v<T, const std::string&, const NodeConfig&, const Args&...>,
                  "node types need a constructor T(const std::string& name, const bt::NodeConfig& config, args...)");
    PortsList ports;
    if constexpr (detail::HasProvidedPorts<T>::value) ports = T::providedPorts();
    registerManifest({id, detail::categoryOf<T>(), std::move(ports),
                      [args...](const std::string& name, const NodeConfig& config) -> std::unique_ptr<Node> {
                        return std::make_unique<T>(name, config, args...);
                      },
                      {}});
  }
  void registerSimpleAction(const std::string& id, TickFunction fn, PortsList ports = {});
  void registerSimpleCondition(const std::string& id, TickFunction fn, PortsList ports = {});
  void registerManifest(NodeManifest manifest);

  /// `source` names the text in errors and is the base of relative <include> paths. `main_tree`, if not
  /// empty, is the <BehaviorTree> to run (else main_tree_to_execute, else the only tree). Throws
  /// common::InputError for anything wrong with the XML.
  Tree createTreeFromText(const std::string& xml, const std::string& source = "<text>",
                          const std::string& main_tree = "") const;
  Tree createTreeFromFile(const std::string& path, const std::string& main_tree = "") const;

  /// A name scripts and port literals read as `value` (BehaviorTree.CPP's registerScriptingEnum).
  void registerScriptingEnum(const std::string& name, int value);
  const script::EnumTable& scriptingEnums() const noexcept { return enums_; }
  /// Where warnings go (deprecated node IDs), one line each; default: std::cerr.
  void setWarningSink(std::function<void(const std::string&)> sink) { warn_ = std::move(sink); }
  void warn(const std::string& line) const;

  const NodeManifest* manifest(const std::string& id) const;
  const std::map<std::string, NodeManifest>& manifests() const noexcept { return manifests_; }

 private:
  std::map<std::string, NodeManifest> manifests_;
  script::EnumTable enums_;
  std::function<void(const std::string&)> warn_;
};

}  // namespace bt
