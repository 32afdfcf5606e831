#include "bt/tree.hpp"

#include <algorithm>
#include <cmath>

namespace bt {

Tree::Tree() : context_(std::make_unique<TreeContext>()) {
  clock_ = [this] { return manual_clock_.now(); };
}
Tree::~Tree() = default;

// The default clock captures `this`; after a move it must point at the new owner's ManualClock.
Tree::Tree(Tree&& other) noexcept { *this = std::move(other); }
Tree& Tree::operator=(Tree&& other) noexcept {
  context_ = std::move(other.context_);
  blackboards_ = std::move(other.blackboards_);
  owned_ = std::move(other.owned_);
  nodes_ = std::move(other.nodes_);
  manual_clock_ = other.manual_clock_;
  external_clock_ = other.external_clock_;
  last_status_ = other.last_status_;
  main_tree_id_ = std::move(other.main_tree_id_);
  if (external_clock_) clock_ = std::move(other.clock_);
  else clock_ = [this] { return manual_clock_.now(); };
  return *this;
}

Status Tree::tickOnce() {
  context_->now_s = clock_();
  ++context_->tick_index;
  Node& top = root();
  last_status_ = top.executeTick();
  if (last_status_ != Status::Running) top.haltNode();  // resets to Idle: the next tick starts over
  return last_status_;
}

Status Tree::tickWhileRunning(double period_s, const std::function<void(double)>& advance_to, double max_duration_s) {
  if (!(period_s > 0.0) || !std::isfinite(period_s)) throw LogicError("tickWhileRunning: period_s must be > 0");
  if (!advance_to && external_clock_)
    throw LogicError("tickWhileRunning: the tree has an injected clock, so a function to advance it is needed");
  const double start_s = clock_();
  for (std::uint64_t k = 1;; ++k) {
    const Status s = tickOnce();
    if (s != Status::Running) return s;
    const double next_s = start_s + static_cast<double>(k) * period_s;
    if (next_s - start_s > max_duration_s) {
      haltTree();
      return Status::Running;
    }
    if (advance_to) advance_to(next_s);
    else manual_clock_.set(next_s);
    if (clock_() < next_s - 1e-9 * std::max(1.0, std::abs(next_s)))
      throw LogicError("tickWhileRunning: the clock did not advance to the next tick time");
  }
}

void Tree::haltTree() {
  context_->preempted.clear();
  root().haltNode();
}

void Tree::setClock(Clock clock) {
  if (!clock) throw LogicError("setClock: empty clock");
  clock_ = std::move(clock);
  external_clock_ = true;
}

void Tree::addObserver(TreeObserver& observer) { context_->observers.push_back(&observer); }

void Tree::removeObserver(TreeObserver& observer) {
  auto& list = context_->observers;
  list.erase(std::remove(list.begin(), list.end(), &observer), list.end());
}

}  // namespace bt
