#pragma once
// A built tree: owns its nodes and blackboards; ticked from the root at the caller's rate.
// Time comes only from the injected clock (simulation seconds), never from wall time.
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <vector>

#include "bt/node.hpp"

namespace bt {

/// Returns the current time in seconds (e.g. the simulation time).
using Clock = std::function<double()>;

/// The default clock of a tree: time moves only when told to.
class ManualClock {
 public:
  double now() const noexcept { return now_s_; }
  void set(double t_s) noexcept { now_s_ = t_s; }
  void advance(double dt_s) noexcept { now_s_ += dt_s; }

 private:
  double now_s_ = 0.0;
};

class Tree {
 public:
  Tree();
  ~Tree();
  Tree(Tree&&) noexcept;
  Tree& operator=(Tree&&) noexcept;

  /// Reads the clock once, ticks the root once. A finished root is reset to Idle afterwards, so the next
  /// tick starts the tree over. Allocation-free once the tree is built (unless an observer allocates).
  Status tickOnce();

  /// Ticks every `period_s` of tree time until the root is not Running. Between ticks it calls
  /// `advance_to(t_next_s)`, which must bring the clock to t_next_s (step the physics, ...); with no
  /// function the tree's ManualClock is set (only valid without an injected clock). After
  /// `max_duration_s` the tree is halted and Running is returned. Throws LogicError if the clock did
  /// not reach t_next_s.
  Status tickWhileRunning(double period_s, const std::function<void(double t_next_s)>& advance_to = {},
                          double max_duration_s = std::numeric_limits<double>::infinity());

  /// Halts every running node (each onHalted exactly once) and resets the tree to Idle.
  void haltTree();

  Blackboard& blackboard() { return *blackboards_.front(); }
  const Blackboard& blackboard() const { return *blackboards_.front(); }

  /// Replaces the clock (default: manualClock()).
  void setClock(Clock clock);
  ManualClock& manualClock() noexcept { return manual_clock_; }
  double now() const { return clock_(); }

  void addObserver(TreeObserver& observer);
  void removeObserver(TreeObserver& observer);

  Node& root() const { return *nodes_.front(); }
  /// All nodes in depth-first order; nodes()[i]->uid() == i.
  const std::vector<Node*>& nodes() const noexcept { return nodes_; }
  std::uint64_t tickCount() const noexcept { return context_->tick_index; }
  /// What the root returned on the last tick (Idle before the first).
  Status lastStatus() const noexcept { return last_status_; }
  /// The ID of the <BehaviorTree> that is the root.
  const std::string& mainTreeId() const noexcept { return main_tree_id_; }

 private:
  friend class TreeBuilder;
  std::unique_ptr<TreeContext> context_;
  std::vector<std::unique_ptr<Blackboard>> blackboards_;  // [0] is the root blackboard
  std::vector<std::unique_ptr<Node>> owned_;
  std::vector<Node*> nodes_;
  ManualClock manual_clock_;
  Clock clock_;
  bool external_clock_ = false;
  Status last_status_ = Status::Idle;
  std::string main_tree_id_;
};

}  // namespace bt
