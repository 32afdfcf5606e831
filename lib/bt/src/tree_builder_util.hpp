#pragma once
// Helpers shared by the tree builder's files (private to lib/bt).
#include <tinyxml2.h>

#include <algorithm>
#include <cctype>
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

#include "bt/ports.hpp"
#include "bt/script.hpp"

namespace bt::builder {

using tinyxml2::XMLAttribute;
using tinyxml2::XMLElement;

inline bool isExplicitTag(const char* tag) {
  return std::strcmp(tag, "Action") == 0 || std::strcmp(tag, "Condition") == 0 || std::strcmp(tag, "Control") == 0 ||
         std::strcmp(tag, "Decorator") == 0;
}

/// The registration ID of an element: <Sequence> or <Action ID="Insert">.
inline const char* elementId(const XMLElement& el) {
  if (isExplicitTag(el.Name())) return el.Attribute("ID");
  return el.Name();
}

inline int childElementCount(const XMLElement& el) {
  int n = 0;
  for (const XMLElement* c = el.FirstChildElement(); c != nullptr; c = c->NextSiblingElement()) ++n;
  return n;
}

/// "{key}" -> key ("{=}" -> the port's own name); anything else is a literal.
inline bool blackboardKey(const std::string& text, const std::string& port, std::string& key) {
  if (text.size() < 2 || text.front() != '{' || text.back() != '}') return false;
  key = text.substr(1, text.size() - 2);
  if (key == "=") key = port;
  return true;
}

inline std::size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

inline std::string portList(const PortsList& ports) {
  if (ports.empty()) return "none";
  std::string out;
  for (const PortInfo& p : ports) out += (out.empty() ? "" : ", ") + p.name;
  return out;
}

inline std::string_view trimmed(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

/// A pre/post-condition attribute: its slot in NodeScripts (pre: 0-3, post: 4-7), or -1.
inline int scriptSlot(const char* name) {
  for (int i = 0; i < NodeScripts::kPreCount; ++i)
    if (std::strcmp(name, NodeScripts::kPreNames[i]) == 0) return i;
  for (int i = 0; i < NodeScripts::kPostCount; ++i)
    if (std::strcmp(name, NodeScripts::kPostNames[i]) == 0) return NodeScripts::kPreCount + i;
  return -1;
}
inline bool scriptAttribute(const char* name) { return scriptSlot(name) >= 0; }
/// Written by BehaviorTree.CPP's WriteTreeToXML with metadata (and so in a .btlog's tree).
inline bool groot2Metadata(const char* name) { return std::strcmp(name, "_uid") == 0 || std::strcmp(name, "_fullpath") == 0; }

inline bool ignoredAttribute(const char* name) {
  return std::strcmp(name, "name") == 0 || std::strcmp(name, "_description") == 0;
}


}  // namespace bt::builder
