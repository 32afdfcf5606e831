#include "bt/trace.hpp"

#include <algorithm>
#include <fstream>
#include <ostream>

#include "common/json_file.hpp"

namespace bt {

TickTrace::TickTrace(Tree& tree, std::size_t reserve) : tree_(&tree) {
  transitions_.reserve(reserve);
  tree.addObserver(*this);
}

TickTrace::~TickTrace() { tree_->removeObserver(*this); }

void TickTrace::onTransition(const Node& node, Status from, Status to) {
  transitions_.push_back({node.tickIndex(), node.now(), node.uid(), from, to});
}

std::string TickTrace::transitionJson(const Transition& t) const {
  const Node& node = *tree_->nodes().at(static_cast<std::size_t>(t.uid));
  common::Json j;
  j["event"] = "transition";
  j["tick"] = t.tick;
  j["t_s"] = t.t_s;
  j["uid"] = t.uid;
  j["node"] = node.path();
  j["from"] = toString(t.from);
  j["to"] = toString(t.to);
  return j.dump();
}

std::string TickTrace::countsJson(const Node& node) {
  common::Json j;
  j["event"] = "counts";
  j["uid"] = node.uid();
  j["node"] = node.path();
  j["ticks"] = node.counts().ticks;
  j["successes"] = node.counts().successes;
  j["failures"] = node.counts().failures;
  return j.dump();
}

void TickTrace::writeJsonLines(std::ostream& out) const {
  for (const Transition& t : transitions_) out << transitionJson(t) << '\n';
  for (const Node* node : tree_->nodes()) out << countsJson(*node) << '\n';
}

std::map<std::string, NodeTraceStats> readTraceSummary(const std::string& path) {
  const std::string text = common::readTextFile(path);
  std::map<std::string, NodeTraceStats> stats;
  std::size_t begin = 0;
  for (int line = 1; begin < text.size(); ++line) {
    std::size_t end = text.find('\n', begin);
    if (end == std::string::npos) end = text.size();
    const std::string record = text.substr(begin, end - begin);
    begin = end + 1;
    if (record.find_first_not_of(" \t\r") == std::string::npos) continue;
    const auto fail = [&](const std::string& msg) { return common::InputError({path, line, 0, ""}, msg); };
    common::Json j = common::Json::parse(record, nullptr, false);
    if (j.is_discarded() || !j.is_object()) throw fail("not a JSON object");
    const auto get_string = [&](const char* key) {
      const auto it = j.find(key);
      if (it == j.end() || !it->is_string()) throw fail(std::string("missing string '") + key + "'");
      return it->get<std::string>();
    };
    const auto get_count = [&](const char* key) {
      const auto it = j.find(key);
      if (it == j.end() || !it->is_number_unsigned()) throw fail(std::string("missing count '") + key + "'");
      return it->get<std::uint64_t>();
    };
    const std::string event = get_string("event");
    NodeTraceStats& s = stats[get_string("node")];
    if (event == "transition") {
      Status to = Status::Idle;
      if (!parseStatus(get_string("to"), to)) throw fail("unknown status '" + get_string("to") + "'");
      if (to != Status::Idle) s.last = to;
    } else if (event == "counts") {
      s.counts.ticks += get_count("ticks");
      s.counts.successes += get_count("successes");
      s.counts.failures += get_count("failures");
    } else {
      throw fail("unknown event '" + event + "' (expected transition or counts)");
    }
  }
  return stats;
}

}  // namespace bt
