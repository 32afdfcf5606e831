#include "bt/dot.hpp"

#include <sstream>
#include <vector>

#include "bt/decorator_nodes.hpp"
#include "bt/script.hpp"

namespace bt {
namespace {

std::string escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out;
}

const char* fillFor(Status s) {
  switch (s) {
    case Status::Success: return "#9be39b";
    case Status::Failure: return "#f28b82";
    case Status::Running: return "#fdd663";
    case Status::Idle:
    case Status::Skipped: break;
  }
  return "#ffffff";
}

void emitNode(std::ostream& out, const Node& node, const std::map<std::string, NodeTraceStats>* stats, int depth);

void emitChildren(std::ostream& out, const Node& node, const std::map<std::string, NodeTraceStats>* stats, int depth) {
  for (const Node* child : node.children()) {
    emitNode(out, *child, stats, depth);
    out << "  n" << node.uid() << " -> n" << child->uid() << ";\n";
  }
}

void emitNode(std::ostream& out, const Node& node, const std::map<std::string, NodeTraceStats>* stats, int depth) {
  if (node.category() == NodeCategory::SubTree) {
    // A subtree is a cluster labelled with its tree ID; the SubTree node itself is a small tab.
    const auto& sub = static_cast<const SubTreeNode&>(node);
    out << "  subgraph cluster_" << node.uid() << " {\n  label=\"" << escape(sub.treeId())
        << "\"; style=dashed; color=gray50;\n";
  }
  std::vector<std::string> lines;  // escaped one by one, joined with DOT's "\n"
  std::string shape;
  std::string extra;
  const std::string symbol = controlSymbol(node.registrationId());
  switch (node.category()) {
    case NodeCategory::Control:
      shape = "box";
      lines.push_back(symbol.empty() ? node.registrationId() : symbol);
      if (node.name() != node.registrationId()) lines.push_back(node.name());
      extra = ", fontsize=18";
      break;
    case NodeCategory::Decorator:
      shape = "hexagon";
      lines.push_back(node.registrationId());
      if (node.name() != node.registrationId()) lines.push_back(node.name());
      for (const PortBinding& p : node.ports())
        lines.push_back(p.name + "=" + (p.key.empty() ? p.entry->toText() : "{" + p.key + "}"));
      break;
    case NodeCategory::SubTree: shape = "tab"; lines.push_back(node.name()); break;
    case NodeCategory::Action: shape = "box"; lines.push_back(node.name()); break;
    case NodeCategory::Condition: shape = "ellipse"; lines.push_back(node.name()); break;
  }
  if (node.category() != NodeCategory::Decorator)
    for (const PortBinding& p : node.ports())
      if (p.program) lines.push_back(p.program->text());  // Script's code, shown as written
  forEachScript(node, [&](const char* attribute, const script::Program& program) {
    lines.push_back(std::string(attribute) + ": " + program.text());
  });
  // Without a trace, control nodes are shaded so they stand apart from the action boxes.
  std::string fill = node.category() == NodeCategory::Control ? "#e8eaed" : "#ffffff";
  if (stats != nullptr) {
    const auto it = stats->find(node.path());
    if (it != stats->end()) {
      fill = fillFor(it->second.last);
      const NodeCounts& c = it->second.counts;
      lines.push_back("ticks " + std::to_string(c.ticks) + "  S " + std::to_string(c.successes) + "  F " +
                      std::to_string(c.failures));
    } else {
      fill = "#eeeeee";  // never ticked in the trace
    }
  }
  std::string label;
  for (const std::string& line : lines) label += (label.empty() ? "" : "\\n") + escape(line);
  out << "  n" << node.uid() << " [shape=" << shape << ", style=filled, fillcolor=\"" << fill << "\", label=\""
      << label << "\"" << extra << "];\n";
  emitChildren(out, node, stats, depth + 1);
  if (node.category() == NodeCategory::SubTree) out << "  }\n";
}

}  // namespace

std::string controlSymbol(const std::string& id) {
  if (id == "Sequence") return "→";
  if (id == "ReactiveSequence") return "R→";
  if (id == "SequenceWithMemory") return "→*";
  if (id == "Fallback") return "?";
  if (id == "ReactiveFallback") return "R?";
  if (id == "Parallel") return "⇉";
  if (id == "ParallelAll") return "⇉ all";
  if (id == "AsyncSequence") return "→ async";
  if (id == "AsyncFallback") return "? async";
  if (id == "SequenceStar") return "→*";
  return {};
}

std::string toDot(const Tree& tree, const std::map<std::string, NodeTraceStats>* stats) {
  std::ostringstream out;
  out << "digraph \"" << escape(tree.mainTreeId()) << "\" {\n"
      << "  graph [rankdir=TB, fontname=\"DejaVu Sans\", label=\"" << escape(tree.mainTreeId())
      << "\", labelloc=t, ordering=out];\n  node [fontname=\"DejaVu Sans\"];\n  edge [arrowhead=none];\n";
  emitNode(out, tree.root(), stats, 0);
  out << "}\n";
  return out.str();
}

}  // namespace bt
