#pragma once
// Tick trace: status transitions (tick index, tree time, node path, from, to) and per-node counts of
// ticks, successes and failures, written as JSON Lines:
//   {"event":"transition","tick":3,"t_s":0.02,"uid":4,"node":"Main/Sequence/Insert","from":"IDLE","to":"RUNNING"}
//   {"event":"counts","uid":4,"node":"Main/Sequence/Insert","ticks":10,"successes":1,"failures":0}
#include <cstdint>
#include <iosfwd>
#include <map>
#include <string>
#include <vector>

#include "bt/tree.hpp"

namespace bt {

struct Transition {
  std::uint64_t tick = 0;
  double t_s = 0.0;
  int uid = 0;
  Status from = Status::Idle;
  Status to = Status::Idle;
};

/// Records every transition of one tree while it lives (attached in the constructor). Recording
/// appends to a vector: reserve enough to keep ticks allocation-free.
class TickTrace final : public TreeObserver {
 public:
  explicit TickTrace(Tree& tree, std::size_t reserve = 0);
  ~TickTrace() override;
  TickTrace(const TickTrace&) = delete;
  TickTrace& operator=(const TickTrace&) = delete;

  void onTransition(const Node& node, Status from, Status to) override;
  const std::vector<Transition>& transitions() const noexcept { return transitions_; }
  void clear() noexcept { transitions_.clear(); }

  /// Every transition, then the counts of every node.
  void writeJsonLines(std::ostream& out) const;
  std::string transitionJson(const Transition& t) const;
  static std::string countsJson(const Node& node);

 private:
  Tree* tree_;
  std::vector<Transition> transitions_;
};

/// What a trace says about one node: its last status other than Idle and its summed counts.
struct NodeTraceStats {
  Status last = Status::Idle;
  NodeCounts counts;
};

/// Reads a trace file (several trials may be appended). Key: node path. Throws common::InputError
/// (file and line) for a malformed record.
std::map<std::string, NodeTraceStats> readTraceSummary(const std::string& path);

}  // namespace bt
