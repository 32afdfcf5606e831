// Scripts in the XML: the pre/post-condition attributes and script ports, parsed when the tree is built.
#include "tree_builder.hpp"

#include <algorithm>

#include "tree_builder_util.hpp"

namespace bt {
using namespace builder;

std::shared_ptr<script::Program> TreeBuilder::parseScript(const XMLElement& el, const std::string& attribute,
                                                          const std::string& text) const {
  std::shared_ptr<script::Program> program;
  try {
    program = script::Program::parse(text);
  } catch (const script::SyntaxError& e) {
    throw scriptError(el, attribute, e);
  }
  return program;
}

void TreeBuilder::attachScripts(const XMLElement& el, Node& node) {
  for (const XMLAttribute* a = el.FirstAttribute(); a != nullptr; a = a->Next()) {
    const int slot = scriptSlot(a->Name());
    if (slot < 0) continue;
    if (!node.scripts_) node.scripts_ = std::make_unique<NodeScripts>();
    std::unique_ptr<script::Program>& target = slot < NodeScripts::kPreCount
                                                   ? node.scripts_->pre[slot]
                                                   : node.scripts_->post[slot - NodeScripts::kPreCount];
    try {
      target = script::Program::parse(a->Value());
    } catch (const script::SyntaxError& e) {
      throw scriptError(el, a->Name(), e);
    }
    scripts_.push_back({target.get(), &node, &el, a->Name()});
  }
  for (const PortBinding& b : node.config_.ports)
    if (b.program) scripts_.push_back({b.program.get(), &node, &el, b.name});
}

// tinyxml2 gives elements a line but attributes no position: find the attribute in the document's text,
// then walk its value as the parser decoded it (an entity such as &amp; is one character of the script).
common::InputError TreeBuilder::scriptError(const XMLElement& el, const std::string& attribute,
                                            const script::SyntaxError& e) const {
  const std::string file = error(&el, "").where().file;
  const std::string message = attribute + ": " + e.what();
  const auto it = doc_text_.find(el.GetDocument());
  if (it == doc_text_.end()) return common::InputError({file, el.GetLineNum(), 0, ""}, message);
  const std::string& text = it->second;
  std::size_t pos = 0;
  for (int line = 1; line < el.GetLineNum() && pos != std::string::npos; ++line) {
    pos = text.find('\n', pos);
    if (pos != std::string::npos) ++pos;
  }
  if (pos != std::string::npos) pos = text.find(std::string("<") + el.Name(), pos);
  std::size_t value = std::string::npos;
  while (pos != std::string::npos && pos < text.size() && text[pos] != '>') {
    pos = text.find(attribute, pos + 1);
    if (pos == std::string::npos) break;
    std::size_t q = pos + attribute.size();
    const bool starts = std::isspace(static_cast<unsigned char>(text[pos - 1]));
    while (q < text.size() && std::isspace(static_cast<unsigned char>(text[q]))) ++q;
    if (!starts || q >= text.size() || text[q] != '=') continue;
    ++q;
    while (q < text.size() && std::isspace(static_cast<unsigned char>(text[q]))) ++q;
    if (q < text.size() && (text[q] == '"' || text[q] == '\'')) value = q + 1;
    break;
  }
  if (value == std::string::npos) return common::InputError({file, el.GetLineNum(), 0, ""}, message);
  std::size_t raw = value;
  for (std::size_t decoded = 0; decoded < e.offset() && raw < text.size(); ++decoded) {
    if (text[raw] == '&') {
      const std::size_t semi = text.find(';', raw);
      raw = semi == std::string::npos ? raw + 1 : semi + 1;
    } else {
      ++raw;
    }
  }
  const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(raw), '\n'));
  const std::size_t line_start = text.rfind('\n', raw == 0 ? 0 : raw - 1);
  const int column = static_cast<int>(raw - (line_start == std::string::npos || raw == 0 ? 0 : line_start + 1)) + 1;
  return common::InputError({file, line, column, ""}, message);
}

}  // namespace bt
