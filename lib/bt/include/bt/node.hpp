#pragma once
// The base of every node. A Node is live state (status, counts, bound ports) built by the Factory
// from a static description (its registered type and XML element); it is owned by its bt::Tree.
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "bt/blackboard.hpp"
#include "bt/ports.hpp"
#include "bt/status.hpp"

namespace bt {

enum class NodeCategory { Action, Condition, Control, Decorator, SubTree };
const char* toString(NodeCategory category) noexcept;

class Node;
struct NodeScripts;
namespace script {
class Program;
}

/// Sees every status change of every node of a tree (also resets to Idle and halts).
class TreeObserver {
 public:
  virtual ~TreeObserver() = default;
  virtual void onTransition(const Node& node, Status from, Status to) = 0;
};

/// State shared by the nodes of one tree for the duration of a tick. Owned by the Tree.
struct TreeContext {
  double now_s = 0.0;            ///< the tree clock, read once at the start of each tick
  std::uint64_t tick_index = 0;  ///< 1 for the first tick
  std::vector<TreeObserver*> observers;
  /// Running children that a reactive parent is about to move on from (see ReactiveSequence).
  /// Capacity is reserved at creation, so ticks never allocate here.
  std::vector<Node*> preempted;
  /// Halts the preempted children: called before a stateful action starts.
  void flushPreemptions();
};

/// A port after the tree was built: where its value lives.
struct PortBinding {
  std::string name;
  PortDirection direction = PortDirection::Input;
  const std::type_info* type = nullptr;
  std::string type_name;
  Entry* entry = nullptr;          ///< blackboard entry or `literal`
  std::shared_ptr<Entry> literal;  ///< owns the value of a literal port
  std::string key;                 ///< blackboard key; empty for a literal
  std::shared_ptr<script::Program> program;  ///< a script port (Script's code): parsed at creation
};

/// What a node gets from the Factory at construction (constructor signature: (name, config)).
struct NodeConfig {
  std::string registration_id;
  std::string path;  ///< unique within the tree, e.g. "MainTree/Sequence/Insert"
  int uid = 0;       ///< index in Tree::nodes() (depth-first order)
  int xml_line = 0;
  std::string source;  ///< the file the node's element is in (an <include>d one, perhaps)
  Blackboard* blackboard = nullptr;
  TreeContext* context = nullptr;
  const std::map<std::string, int, std::less<>>* enums = nullptr;  ///< the factory's scripting enums
  std::vector<PortBinding> ports;
};

/// Per-node counters, kept by the engine on every tick.
struct NodeCounts {
  std::uint64_t ticks = 0;
  std::uint64_t successes = 0;
  std::uint64_t failures = 0;
};

class Node {
 public:
  Node(std::string name, NodeConfig config, NodeCategory category);
  virtual ~Node();
  Node(const Node&) = delete;
  Node& operator=(const Node&) = delete;

  /// Ticks the node: calls tick(), counts, records the new status, notifies observers. Inline, so that a
  /// parent's loop over its children pays one call per child (the virtual tick()).
  Status executeTick() {
    if (__builtin_expect(scripts_ != nullptr, 0)) return executeScriptedTick();
    return record(tick());
  }
  /// Halts the node if it is Running (halt() is called exactly once), then sets it Idle.
  void haltNode();

  Status status() const noexcept { return status_; }
  NodeCategory category() const noexcept { return category_; }
  const std::string& name() const noexcept { return name_; }
  const std::string& registrationId() const noexcept { return config_.registration_id; }
  const std::string& path() const noexcept { return config_.path; }
  int uid() const noexcept { return config_.uid; }
  int xmlLine() const noexcept { return config_.xml_line; }
  const NodeCounts& counts() const noexcept { return counts_; }
  const std::vector<Node*>& children() const noexcept { return children_; }
  const std::vector<PortBinding>& ports() const noexcept { return config_.ports; }
  Blackboard& blackboard() const noexcept { return *config_.blackboard; }
  /// Tree time of the current tick (s), from the tree's injected clock.
  double now() const noexcept { return config_.context->now_s; }
  std::uint64_t tickIndex() const noexcept { return config_.context->tick_index; }

  /// Value of an input (or in/out) port. Throws LogicError for an unknown port, a type other than the
  /// declared one, or a blackboard entry not yet written. Never allocates.
  template <class T>
  const T& getInput(std::string_view port) const {
    return static_cast<const TypedEntry<T>&>(inputEntry(port, typeid(T))).value;
  }
  /// Writes an output (or in/out) port. Same errors as getInput.
  template <class V>
  void setOutput(std::string_view port, const V& value) {
    using T = StoredType_t<V>;
    Entry& e = outputEntry(port, typeid(T));
    static_cast<TypedEntry<T>&>(e).value = value;
    e.markWritten();
  }
  /// The binding of `port`, or nullptr.
  const PortBinding* findPort(std::string_view port) const noexcept;

  /// The parsed script of a script port (see ScriptPort), bound to this node's blackboard.
  script::Program& scriptPort(std::string_view port) const;
  /// The pre/post-condition scripts (`_skipIf`, ...), or nullptr: most nodes have none.
  const NodeScripts* scripts() const noexcept { return scripts_.get(); }

  /// Checked after the children are attached; returns an error message, empty if fine.
  virtual std::string validate() const { return {}; }

 protected:
  virtual Status tick() = 0;
  /// Called by haltNode() when the node is Running: stop what runs (control nodes halt children).
  virtual void halt() {}

  void setStatus(Status status) {
    if (status == status_) return;
    const Status from = status_;
    status_ = status;
    if (!config_.context->observers.empty()) notify(from, status);
  }
  /// The typed storage behind an input port, for nodes that read it every tick without a name lookup.
  /// Check written() before reading a blackboard-bound entry.
  template <class T>
  const TypedEntry<T>& inputStorage(std::string_view port) const {
    return static_cast<const TypedEntry<T>&>(*binding(port, typeid(T)).entry);
  }
  /// The value behind inputStorage(). An unwritten entry is an InputError (built-in nodes read only what
  /// the XML names), where getInput's is a LogicError.
  template <class T>
  const T& read(const TypedEntry<T>& storage, const char* port) const {
    if (!storage.written()) unwrittenPort(port);
    return storage.value;
  }
  /// A tick found the tree file's data wrong (a Switch's key missing, a copy between types):
  /// common::InputError at this node's file and line.
  [[noreturn]] void badInput(const std::string& message) const;
  void haltChild(std::size_t index) { children_[index]->haltNode(); }
  void haltChildren(std::size_t first = 0);
  void resetChildren() { haltChildren(0); }
  TreeContext& context() const noexcept { return *config_.context; }
  /// Names registered with Factory::registerScriptingEnum.
  const std::map<std::string, int, std::less<>>& enums() const;

 private:
  friend class TreeBuilder;
  /// Called once by the builder after the children are attached: size per-child state here, so
  /// that ticks never allocate.
  virtual void afterChildrenAttached() {}
  Status record(Status result) {
    ++counts_.ticks;
    // Success and Failure first, without a jump table: they are what nearly every tick returns.
    if (result == Status::Success) {
      ++counts_.successes;
    } else if (result == Status::Failure) {
      ++counts_.failures;
    } else if (result != Status::Running || category_ == NodeCategory::Condition) {
      return recordUnusual(result);
    }
    setStatus(result);
    return result;
  }
  Status recordUnusual(Status result);
  void notify(Status from, Status to);
  Status executeScriptedTick();
  const Entry& inputEntry(std::string_view port, const std::type_info& type) const;
  Entry& outputEntry(std::string_view port, const std::type_info& type);
  const PortBinding& binding(std::string_view port, const std::type_info& type) const;
  [[noreturn]] void unwrittenPort(const char* port) const;

  // What a tick touches first, together at the front of the object.
  Status status_ = Status::Idle;
  NodeCategory category_;
  NodeCounts counts_;
  std::unique_ptr<NodeScripts> scripts_;
  std::vector<Node*> children_;  // owned by the Tree
  std::string name_;
  NodeConfig config_;
};

}  // namespace bt
