#include "bt/btlog.hpp"

#include <sstream>
#include <stdexcept>

#include "bt/decorator_nodes.hpp"
#include "bt/script.hpp"
#include "common/binary_file.hpp"
#include "common/input_error.hpp"

namespace bt {
namespace {

constexpr char kMagic[] = "BTCPP4-FileLogger2";
constexpr std::size_t kMagicSize = sizeof(kMagic) - 1;
constexpr std::size_t kRecordSize = 9;

std::string escapeXml(const std::string& s) {
  std::string out;
  for (const char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\n': out += "&#10;"; break;
      default: out += c;
    }
  }
  return out;
}

const char* modelTag(NodeCategory c) {
  switch (c) {
    case NodeCategory::Action: return "Action";
    case NodeCategory::Condition: return "Condition";
    case NodeCategory::Control: return "Control";
    case NodeCategory::Decorator: return "Decorator";
    case NodeCategory::SubTree: return "SubTree";
  }
  return "Action";
}

// Writes `node` (and its subtree up to any SubTree) into one <BehaviorTree>; SubTree children are queued.
void writeNode(std::ostream& out, const Node& node, int depth, std::vector<const Node*>& subtrees) {
  const std::string indent(static_cast<std::size_t>(2 * depth), ' ');
  const bool subtree = node.category() == NodeCategory::SubTree;
  out << indent << '<' << (subtree ? std::string("SubTree") : node.registrationId());
  if (subtree) out << " ID=\"" << escapeXml(static_cast<const SubTreeNode&>(node).treeId()) << '"';
  out << " name=\"" << escapeXml(node.name()) << "\" _uid=\"" << node.uid() + 1 << '"';
  if (subtree) out << " _fullpath=\"" << escapeXml(node.path()) << '"';
  for (const PortBinding& p : node.ports()) {
    if (!p.key.empty()) out << ' ' << escapeXml(p.name) << "=\"{" << escapeXml(p.key) << "}\"";
    else if (p.program) out << ' ' << escapeXml(p.name) << "=\"" << escapeXml(p.program->text()) << '"';
  }
  // The scripts Groot2 shows on the node (a replay without them would hide why a node was skipped).
  forEachScript(node, [&](const char* attribute, const script::Program& program) {
    out << ' ' << attribute << "=\"" << escapeXml(program.text()) << '"';
  });
  if (subtree || node.children().empty()) {
    out << "/>\n";
    if (subtree) subtrees.push_back(&node);
    return;
  }
  out << ">\n";
  for (const Node* child : node.children()) writeNode(out, *child, depth + 1, subtrees);
  out << indent << "</" << node.registrationId() << ">\n";
}

void putLe(std::string& out, std::uint64_t value, int bytes) {
  for (int i = 0; i < bytes; ++i) out += static_cast<char>((value >> (8 * i)) & 0xFF);
}

std::uint64_t getLe(const std::string& in, std::size_t at, int bytes) {
  std::uint64_t v = 0;
  for (int i = 0; i < bytes; ++i) v |= static_cast<std::uint64_t>(static_cast<unsigned char>(in[at + i])) << (8 * i);
  return v;
}

}  // namespace

std::string btLogTreeXml(const Tree& tree) {
  std::ostringstream out;
  out << "<root BTCPP_format=\"4\" main_tree_to_execute=\"" << escapeXml(tree.mainTreeId()) << "\">\n";
  std::vector<const Node*> subtrees;
  out << "  <BehaviorTree ID=\"" << escapeXml(tree.mainTreeId()) << "\" _fullpath=\"\">\n";
  writeNode(out, tree.root(), 2, subtrees);
  out << "  </BehaviorTree>\n";
  for (std::size_t i = 0; i < subtrees.size(); ++i) {
    const auto& sub = static_cast<const SubTreeNode&>(*subtrees[i]);
    out << "  <BehaviorTree ID=\"" << escapeXml(sub.treeId()) << "\" _fullpath=\"" << escapeXml(sub.path()) << "\">\n";
    for (const Node* child : sub.children()) writeNode(out, *child, 2, subtrees);
    out << "  </BehaviorTree>\n";
  }
  // Groot2 needs the category of every type that is not one of BehaviorTree.CPP's built-ins.
  out << "  <TreeNodesModel>\n";
  std::vector<std::string> seen;
  for (const Node* node : tree.nodes()) {
    if (node->category() == NodeCategory::Control || node->category() == NodeCategory::SubTree) continue;
    bool known = false;
    for (const auto& s : seen) known = known || s == node->registrationId();
    if (known) continue;
    seen.push_back(node->registrationId());
    out << "    <" << modelTag(node->category()) << " ID=\"" << escapeXml(node->registrationId()) << "\"/>\n";
  }
  out << "  </TreeNodesModel>\n</root>\n";
  return out.str();
}

std::string encodeBtLog(const Tree& tree, const std::vector<Transition>& transitions, std::int64_t first_timestamp_us) {
  if (tree.nodes().size() >= 0xFFFF) throw std::invalid_argument("btlog: the tree has more than 65534 nodes");
  const std::string xml = btLogTreeXml(tree);
  std::string out(kMagic, kMagicSize);
  out += '\x01';
  putLe(out, static_cast<std::uint64_t>(xml.size()), 4);
  out += xml;
  putLe(out, static_cast<std::uint64_t>(first_timestamp_us), 8);
  for (const Transition& t : transitions) {
    if (!(t.t_s >= 0)) throw std::invalid_argument("btlog: a transition before the log's first timestamp");
    putLe(out, static_cast<std::uint64_t>(t.t_s * 1e6 + 0.5), 6);
    putLe(out, static_cast<std::uint64_t>(t.uid + 1), 2);
    out += static_cast<char>(t.to);
  }
  return out;
}

BtLog readBtLog(const std::string& path) {
  const std::string in = common::readBinaryFile(path);
  const auto fail = [&](std::size_t at, const std::string& msg) {
    return common::InputError({path, 0, 0, "byte " + std::to_string(at)}, msg);
  };
  if (in.size() < kMagicSize + 5 || in.compare(0, kMagicSize, kMagic) != 0)
    throw fail(0, "not a BehaviorTree.CPP FileLogger2 log (no \"BTCPP4-FileLogger2\" header)");
  if (in[kMagicSize] != '\x01') throw fail(kMagicSize, "unknown FileLogger2 protocol version");
  const std::size_t xml_size = getLe(in, kMagicSize + 1, 4), xml_at = kMagicSize + 5;
  if (xml_size > in.size() - xml_at || in.size() - xml_at - xml_size < 8)
    throw fail(kMagicSize + 1, "the XML size runs past the end of the file");
  BtLog log;
  log.xml = in.substr(xml_at, xml_size);
  std::size_t at = xml_at + xml_size;
  log.first_timestamp_us = static_cast<std::int64_t>(getLe(in, at, 8));
  at += 8;
  if ((in.size() - at) % kRecordSize != 0) throw fail(at, "a truncated transition record at the end");
  for (; at < in.size(); at += kRecordSize) {
    const auto status = static_cast<unsigned char>(in[at + 8]);
    if (status > static_cast<unsigned char>(Status::Failure)) throw fail(at + 8, "unknown status " + std::to_string(status));
    log.records.push_back({getLe(in, at, 6), static_cast<std::uint16_t>(getLe(in, at + 6, 2)), static_cast<Status>(status)});
  }
  return log;
}

}  // namespace bt
