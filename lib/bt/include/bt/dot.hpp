#pragma once
// Graphviz DOT of a tree, with the paper's Table I symbols: → Sequence, ? Fallback, ⇉ Parallel
// (control nodes drawn as boxes carrying the symbol), box Action, ellipse Condition, hexagon
// decorator, subtrees as clusters. With trace statistics: filled by last status, counts annotated.
#include <map>
#include <string>

#include "bt/trace.hpp"
#include "bt/tree.hpp"

namespace bt {

/// The Table I symbol of a control node's registration ID ("→", "R→", "→*", "?", "R?", "⇉"), else "".
std::string controlSymbol(const std::string& registration_id);

std::string toDot(const Tree& tree, const std::map<std::string, NodeTraceStats>* stats = nullptr);

}  // namespace bt
