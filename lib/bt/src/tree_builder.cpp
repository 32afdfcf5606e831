#include "tree_builder.hpp"

#include <tinyxml2.h>

#include <algorithm>
#include <cctype>
#include <cstring>
#include <iostream>
#include <filesystem>

#include "bt/script.hpp"
#include "common/json_file.hpp"

namespace bt {
namespace {

using tinyxml2::XMLAttribute;
using tinyxml2::XMLElement;

bool isExplicitTag(const char* tag) {
  return std::strcmp(tag, "Action") == 0 || std::strcmp(tag, "Condition") == 0 || std::strcmp(tag, "Control") == 0 ||
         std::strcmp(tag, "Decorator") == 0;
}

/// The registration ID of an element: <Sequence> or <Action ID="Insert">.
const char* elementId(const XMLElement& el) {
  if (isExplicitTag(el.Name())) return el.Attribute("ID");
  return el.Name();
}

int childElementCount(const XMLElement& el) {
  int n = 0;
  for (const XMLElement* c = el.FirstChildElement(); c != nullptr; c = c->NextSiblingElement()) ++n;
  return n;
}

/// "{key}" -> key ("{=}" -> the port's own name); anything else is a literal.
bool blackboardKey(const std::string& text, const std::string& port, std::string& key) {
  if (text.size() < 2 || text.front() != '{' || text.back() != '}') return false;
  key = text.substr(1, text.size() - 2);
  if (key == "=") key = port;
  return true;
}

std::size_t editDistance(const std::string& a, const std::string& b) {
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

std::string portList(const PortsList& ports) {
  if (ports.empty()) return "none";
  std::string out;
  for (const PortInfo& p : ports) out += (out.empty() ? "" : ", ") + p.name;
  return out;
}

std::string_view trimmed(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

/// A pre/post-condition attribute: its slot in NodeScripts (pre: 0-3, post: 4-7), or -1.
int scriptSlot(const char* name) {
  for (int i = 0; i < NodeScripts::kPreCount; ++i)
    if (std::strcmp(name, NodeScripts::kPreNames[i]) == 0) return i;
  for (int i = 0; i < NodeScripts::kPostCount; ++i)
    if (std::strcmp(name, NodeScripts::kPostNames[i]) == 0) return NodeScripts::kPreCount + i;
  return -1;
}
bool scriptAttribute(const char* name) { return scriptSlot(name) >= 0; }
/// Written by BehaviorTree.CPP's WriteTreeToXML with metadata (and so in a .btlog's tree).
bool groot2Metadata(const char* name) { return std::strcmp(name, "_uid") == 0 || std::strcmp(name, "_fullpath") == 0; }

bool ignoredAttribute(const char* name) {
  return std::strcmp(name, "name") == 0 || std::strcmp(name, "_description") == 0;
}

}  // namespace

std::string displayName(const XMLElement& el) {
  if (const char* n = el.Attribute("name"); n != nullptr && *n != '\0') return n;
  if (std::strcmp(el.Name(), "SubTree") == 0 || isExplicitTag(el.Name())) {
    if (const char* id = el.Attribute("ID")) return id;
  }
  return el.Name();
}

TreeBuilder::TreeBuilder(const Factory& factory, std::string source) : factory_(factory), source_(std::move(source)) {}
TreeBuilder::~TreeBuilder() = default;

common::InputError TreeBuilder::error(const XMLElement* at, const std::string& message) const {
  std::string file = source_;
  if (at != nullptr)
    if (const auto it = doc_source_.find(at->GetDocument()); it != doc_source_.end()) file = it->second;
  return common::InputError({file, at != nullptr ? at->GetLineNum() : 0, 0, ""}, message);
}

const XMLElement& TreeBuilder::load(const std::string& xml, const std::string& source, int depth) {
  // Names and attributes end up in traces and logs (JSON): they must be text. tinyxml2 does not check.
  if (const std::size_t bad = common::invalidUtf8At(xml); bad != std::string::npos) {
    const int line = 1 + static_cast<int>(std::count(xml.begin(), xml.begin() + static_cast<std::ptrdiff_t>(bad), '\n'));
    throw common::InputError({source, line, 0, ""}, "not valid UTF-8 text");
  }
  docs_.push_back(std::make_unique<tinyxml2::XMLDocument>());
  tinyxml2::XMLDocument& doc = *docs_.back();
  doc_source_[&doc] = source;
  doc_text_[&doc] = xml;
  if (const tinyxml2::XMLError status = doc.Parse(xml.c_str(), xml.size()); status != tinyxml2::XML_SUCCESS) {
    if (status == tinyxml2::XML_ELEMENT_DEPTH_EXCEEDED)
      throw common::InputError({source, doc.ErrorLineNum(), 0, ""},
                               "elements nest more than " + std::to_string(TINYXML2_MAX_ELEMENT_DEPTH) +
                                   " deep, the XML parser's limit: move deep branches into their own <BehaviorTree> "
                                   "and use them through <SubTree>");
    throw common::InputError({source, doc.ErrorLineNum(), 0, ""}, std::string("malformed XML: ") + doc.ErrorStr());
  }
  const XMLElement* root = doc.RootElement();
  if (root == nullptr || std::strcmp(root->Name(), "root") != 0)
    throw error(root, "the top element must be <root BTCPP_format=\"4\">");
  for (const XMLAttribute* a = root->FirstAttribute(); a != nullptr; a = a->Next()) {
    if (std::strcmp(a->Name(), "BTCPP_format") == 0) {
      if (std::strcmp(a->Value(), "4") != 0)
        throw error(root, std::string("BTCPP_format=\"") + a->Value() + "\": only version 4 is supported");
    } else if (std::strcmp(a->Name(), "main_tree_to_execute") != 0) {
      throw error(root, std::string("unknown attribute '") + a->Name() + "' of <root>");
    }
  }
  collectTrees(*root, depth);
  return *root;
}

std::string TreeBuilder::chooseMainTree(const XMLElement& root, const std::string& main_tree) const {
  std::string ids;
  for (const auto& [id, el] : trees_) ids += (ids.empty() ? "" : ", ") + id;
  if (!main_tree.empty()) {
    if (trees_.count(main_tree) == 0)
      throw error(&root, "no <BehaviorTree ID=\"" + main_tree + "\"> to run as the main tree (trees: " + ids + ")");
    return main_tree;
  }
  if (const char* m = root.Attribute("main_tree_to_execute")) {
    if (trees_.count(m) == 0)
      throw error(&root, std::string("main_tree_to_execute='") + m + "' names no <BehaviorTree> (trees: " + ids + ")");
    return m;
  }
  if (trees_.size() == 1) return trees_.begin()->first;
  if (trees_.empty()) throw error(&root, "no <BehaviorTree> in the file");
  throw error(&root, "several <BehaviorTree> (" + ids +
                         ") and no main_tree_to_execute to choose one (harness tree FILE --main ID chooses)");
}

Tree TreeBuilder::build(const std::string& xml, const std::string& main_tree) {
  std::error_code ec;
  if (std::filesystem::is_regular_file(source_, ec)) including_.push_back(std::filesystem::weakly_canonical(source_, ec).string());
  const XMLElement& root = load(xml, source_, 0);
  const std::string main_id = chooseMainTree(root, main_tree);

  tree_.blackboards_.push_back(std::make_unique<Blackboard>());
  tree_.main_tree_id_ = main_id;
  expanding_.push_back(main_id);
  const XMLElement& top = treeRootElement(*trees_.at(main_id));
  buildNode(top, *tree_.blackboards_.front(), main_id + "/" + displayName(top));

  // After every port has created its entries, so that a script's `:=` types only the keys no port declares.
  for (const PendingScript& p : scripts_) {
    try {
      p.program->bind(*p.node->config_.blackboard, factory_.scriptingEnums());
    } catch (const script::SyntaxError& e) {
      throw scriptError(*p.element, p.attribute, e);
    }
  }
  for (Node* node : tree_.nodes_) {
    node->afterChildrenAttached();
    if (const std::string problem = node->validate(); !problem.empty())
      throw common::InputError({node->config_.source, node->xmlLine(), 0, ""}, node->registrationId() + ": " + problem);
  }
  tree_.context_->preempted.reserve(tree_.nodes_.size());
  return std::move(tree_);
}

void TreeBuilder::include(const XMLElement& el, int depth) {
  for (const XMLAttribute* a = el.FirstAttribute(); a != nullptr; a = a->Next())
    if (std::strcmp(a->Name(), "path") != 0)
      throw error(&el, std::string("attribute '") + a->Name() + "' of <include> is not supported (only path=\"...\")");
  const char* path_attr = el.Attribute("path");
  if (path_attr == nullptr || *path_attr == '\0') throw error(&el, "<include> without a path attribute");
  if (depth + 1 > kMaxIncludeDepth)
    throw error(&el, "<include> nests more than " + std::to_string(kMaxIncludeDepth) + " files deep");
  namespace fs = std::filesystem;
  // Relative to the including file, as BehaviorTree.CPP resolves it (text without a file: the working directory).
  fs::path path = path_attr;
  if (path.is_relative()) path = fs::path(error(&el, "").where().file).parent_path() / path;
  std::error_code ec;
  if (!fs::is_regular_file(path, ec))
    throw error(&el, "<include path=\"" + std::string(path_attr) + "\">: no such file '" + path.string() + "'");
  const std::string canonical = fs::weakly_canonical(path, ec).string();
  if (std::find(including_.begin(), including_.end(), canonical) != including_.end()) {
    std::string chain;
    for (const std::string& f : including_) chain += f + " -> ";
    throw error(&el, "<include> cycle: " + chain + canonical);
  }
  including_.push_back(canonical);
  load(common::readTextFile(path.string()), path.string(), depth + 1);
  including_.pop_back();
}

void TreeBuilder::collectTrees(const XMLElement& root, int depth) {
  int tree_elements = 0;
  for (const XMLElement* el = root.FirstChildElement("BehaviorTree"); el != nullptr;
       el = el->NextSiblingElement("BehaviorTree"))
    ++tree_elements;
  for (const XMLElement* el = root.FirstChildElement(); el != nullptr; el = el->NextSiblingElement()) {
    const std::string tag = el->Name();
    if (tag == "TreeNodesModel") {
      checkModel(*el);
      continue;
    }
    if (tag == "include") {
      include(*el, depth);
      continue;
    }
    if (tag != "BehaviorTree") throw error(el, "unexpected <" + tag + "> under <root> (expected <BehaviorTree>)");
    const char* id = el->Attribute("ID");
    // 4.x: the one tree of a file needs no ID.
    if ((id == nullptr || *id == '\0') && tree_elements == 1 && depth == 0) id = kLoneTreeId;
    if (id == nullptr || *id == '\0') throw error(el, "<BehaviorTree> without an ID attribute (the file has several)");
    for (const XMLAttribute* a = el->FirstAttribute(); a != nullptr; a = a->Next())
      if (std::strcmp(a->Name(), "ID") != 0 && !ignoredAttribute(a->Name()) && !groot2Metadata(a->Name()))
        throw error(el, std::string("unknown attribute '") + a->Name() + "' of <BehaviorTree>");
    if (!trees_.emplace(id, el).second) throw error(el, std::string("a second <BehaviorTree ID=\"") + id + "\">");
  }
}

// Groot2 writes the palette it drew the tree with. A node it describes that is registered here must agree
// with the registration, or the tree was drawn for other nodes than the ones it will run with.
void TreeBuilder::checkModel(const XMLElement& model) const {
  for (const XMLElement* el = model.FirstChildElement(); el != nullptr; el = el->NextSiblingElement()) {
    const std::string tag = el->Name();
    if (tag == "SubTree") continue;  // its ports are the tree's remappings, checked where it is used
    if (!isExplicitTag(tag.c_str())) throw error(el, "unexpected <" + tag + "> in <TreeNodesModel>");
    const char* id = el->Attribute("ID");
    if (id == nullptr || *id == '\0') throw error(el, "<" + tag + "> in <TreeNodesModel> without an ID attribute");
    const NodeManifest* manifest = factory_.manifest(id);
    if (manifest == nullptr) continue;  // a palette may describe more nodes than a tree uses
    if (tag != toString(manifest->category))
      throw error(el, "<TreeNodesModel> describes '" + std::string(id) + "' as " + tag + ", but it is registered as " +
                          toString(manifest->category));
    for (const XMLElement* p = el->FirstChildElement(); p != nullptr; p = p->NextSiblingElement()) {
      const std::string kind = p->Name();
      PortDirection dir = PortDirection::Input;
      if (kind == "output_port") dir = PortDirection::Output;
      else if (kind == "inout_port") dir = PortDirection::InOut;
      else if (kind != "input_port") throw error(p, "unexpected <" + kind + "> in the model of '" + id + "'");
      const char* name = p->Attribute("name");
      if (name == nullptr) throw error(p, "<" + kind + "> without a name in the model of '" + std::string(id) + "'");
      const auto port = std::find_if(manifest->ports.begin(), manifest->ports.end(),
                                     [&](const PortInfo& info) { return info.name == name; });
      if (port == manifest->ports.end())
        throw error(p, "<TreeNodesModel>: '" + std::string(id) + "' has no port '" + name +
                           "' (declared: " + portList(manifest->ports) + ")");
      if (port->direction != dir)
        throw error(p, "<TreeNodesModel>: port '" + std::string(name) + "' of '" + id + "' is declared as " +
                           (port->direction == PortDirection::Input    ? "input_port"
                            : port->direction == PortDirection::Output ? "output_port"
                                                                       : "inout_port"));
    }
  }
}

const XMLElement& TreeBuilder::treeRootElement(const XMLElement& behavior_tree) const {
  if (childElementCount(behavior_tree) != 1)
    throw error(&behavior_tree, std::string("<BehaviorTree ID=\"") + (behavior_tree.Attribute("ID") != nullptr ? behavior_tree.Attribute("ID") : kLoneTreeId) +
                                    "\"> must have exactly one root node, found " +
                                    std::to_string(childElementCount(behavior_tree)));
  return *behavior_tree.FirstChildElement();
}

Node& TreeBuilder::adopt(std::unique_ptr<Node> node) {
  Node& ref = *node;
  tree_.nodes_.push_back(node.get());
  tree_.owned_.push_back(std::move(node));
  return ref;
}

NodeConfig TreeBuilder::baseConfig(const XMLElement& el, const std::string& id, const std::string& path, Blackboard& bb) {
  NodeConfig config;
  config.registration_id = id;
  config.path = path;
  config.uid = static_cast<int>(tree_.nodes_.size());
  config.xml_line = el.GetLineNum();
  config.source = error(&el, "").where().file;
  config.blackboard = &bb;
  config.context = tree_.context_.get();
  config.enums = &factory_.scriptingEnums();
  return config;
}

Node& TreeBuilder::buildNode(const XMLElement& el, Blackboard& bb, const std::string& path) {
  // Each <SubTree> use is a copy, so a small file can name an exponential tree (30 nested SubTrees used
  // twice each: 2^30 nodes). Far above any real tree, far below what exhausts memory.
  if (tree_.nodes_.size() >= kMaxTreeNodes)
    throw error(&el, "the tree expands to more than " + std::to_string(kMaxTreeNodes) +
                         " nodes (each <SubTree> use is a copy of its tree: are SubTrees nested and used many times?)");
  if (std::strcmp(el.Name(), "SubTree") == 0) return buildSubTree(el, bb, path);
  const char* id_attr = elementId(el);
  if (id_attr == nullptr || *id_attr == '\0') throw error(&el, std::string("<") + el.Name() + "> without an ID attribute");
  const std::string id = id_attr;
  const NodeManifest* manifest = factory_.manifest(id);
  if (manifest == nullptr) {
    std::string best;
    std::size_t best_d = 3;  // suggest only close spellings
    for (const auto& [known, m] : factory_.manifests())
      if (const std::size_t d = editDistance(id, known); d < best_d) best_d = d, best = known;
    throw error(&el, "unknown node ID '" + id + "'" + (best.empty() ? "" : " (did you mean '" + best + "'?)"));
  }
  if (isExplicitTag(el.Name()) && std::strcmp(el.Name(), toString(manifest->category)) != 0)
    throw error(&el, "<" + std::string(el.Name()) + " ID=\"" + id + "\">, but '" + id + "' is registered as " +
                         toString(manifest->category));
  const int kids = childElementCount(el);
  switch (manifest->category) {
    case NodeCategory::Control:
      if (kids < 1) throw error(&el, "control node '" + id + "' needs at least one child");
      break;
    case NodeCategory::Decorator:
      if (kids != 1) throw error(&el, "decorator '" + id + "' needs exactly one child, found " + std::to_string(kids));
      break;
    default:
      if (kids != 0) throw error(&el, "leaf node '" + id + "' (" + toString(manifest->category) + ") cannot have children");
  }
  if (!manifest->deprecated_use.empty())
    factory_.warn(error(&el, "").where().file + ":" + std::to_string(el.GetLineNum()) + ": warning: '" + id +
                  "' is deprecated, use '" + manifest->deprecated_use + "'");
  NodeConfig config = baseConfig(el, id, path, bb);
  config.ports = bindPorts(el, *manifest, bb);
  Node& node = adopt(manifest->builder(displayName(el), config));
  attachScripts(el, node);
  buildChildren(el, node, bb);
  return node;
}

void TreeBuilder::buildChildren(const XMLElement& el, Node& parent, Blackboard& bb) {
  std::vector<const XMLElement*> kids;
  std::map<std::string, int> name_uses;
  for (const XMLElement* c = el.FirstChildElement(); c != nullptr; c = c->NextSiblingElement()) {
    kids.push_back(c);
    ++name_uses[displayName(*c)];
  }
  for (std::size_t i = 0; i < kids.size(); ++i) {
    const std::string name = displayName(*kids[i]);
    // Sibling names are not unique in general: the child index keeps paths unique.
    const std::string path = parent.path() + "/" + name + (name_uses[name] > 1 ? "#" + std::to_string(i) : "");
    Node& child = buildNode(*kids[i], bb, path);
    parent.children_.push_back(&child);
  }
}

Node& TreeBuilder::buildSubTree(const XMLElement& el, Blackboard& parent_bb, const std::string& path) {
  const char* id_attr = el.Attribute("ID");
  if (id_attr == nullptr || *id_attr == '\0') throw error(&el, "<SubTree> without an ID attribute");
  const std::string id = id_attr;
  const auto found = trees_.find(id);
  if (found == trees_.end()) throw error(&el, "<SubTree ID=\"" + id + "\">: no <BehaviorTree> has that ID");
  if (std::find(expanding_.begin(), expanding_.end(), id) != expanding_.end()) {
    std::string chain;
    for (const std::string& t : expanding_) chain += t + " -> ";
    throw error(&el, "SubTree recursion: " + chain + id);
  }
  if (childElementCount(el) != 0) throw error(&el, "<SubTree> cannot have children");

  tree_.blackboards_.push_back(std::make_unique<Blackboard>(tree_.blackboards_.front().get()));
  Blackboard& child_bb = *tree_.blackboards_.back();
  for (const XMLAttribute* a = el.FirstAttribute(); a != nullptr; a = a->Next()) {
    const std::string key = a->Name();
    const std::string value = a->Value();
    if (key == "ID" || ignoredAttribute(a->Name())) continue;
    if (key == "_autoremap") {
      bool on = false;
      if (!Convert<bool>::parse(value, on)) throw error(&el, "_autoremap='" + value + "' is not a bool");
      if (on) child_bb.autoremap(parent_bb);
      continue;
    }
    if (scriptAttribute(key.c_str()) || groot2Metadata(key.c_str())) continue;
    if (!key.empty() && key.front() == '_') throw error(&el, "SubTree attribute '" + key + "' is not supported");
    std::string parent_key;
    if (blackboardKey(value, key, parent_key)) child_bb.remap(key, parent_bb, parent_key);
    else child_bb.setPendingLiteral(key, value);
  }

  Node& node = adopt(std::make_unique<SubTreeNode>(displayName(el), baseConfig(el, "SubTree", path, parent_bb), id));
  attachScripts(el, node);
  expanding_.push_back(id);
  const XMLElement& top = treeRootElement(*found->second);
  Node& child = buildNode(top, child_bb, path + "/" + displayName(top));
  expanding_.pop_back();
  node.children_.push_back(&child);
  return node;
}

std::vector<PortBinding> TreeBuilder::bindPorts(const XMLElement& el, const NodeManifest& manifest, Blackboard& bb) const {
  const std::string& id = manifest.id;
  for (const XMLAttribute* a = el.FirstAttribute(); a != nullptr; a = a->Next()) {
    const std::string name = a->Name();
    if (ignoredAttribute(a->Name()) || (name == "ID" && isExplicitTag(el.Name()))) continue;
    if (!name.empty() && name.front() == '_') {
      if (scriptAttribute(name.c_str()) || groot2Metadata(name.c_str())) continue;
      throw error(&el, "attribute '" + name + "' of '" + id + "' is not supported");
    }
    const bool declared = std::any_of(manifest.ports.begin(), manifest.ports.end(),
                                      [&](const PortInfo& p) { return p.name == name; });
    if (!declared) throw error(&el, "'" + id + "' has no port '" + name + "' (declared: " + portList(manifest.ports) + ")");
  }
  std::vector<PortBinding> out;
  for (const PortInfo& port : manifest.ports) {
    PortBinding b;
    b.name = port.name;
    b.direction = port.direction;
    b.type = port.type;
    b.type_name = port.type_name;
    const char* given = el.Attribute(port.name.c_str());
    std::string text;
    if (given != nullptr) text = given;
    else if (port.default_text) text = *port.default_text;
    else if (port.default_value && port.direction == PortDirection::Input) {
      b.literal = port.default_value->clone();
      b.entry = b.literal.get();
      out.push_back(std::move(b));
      continue;
    } else {
      throw error(&el, "'" + id + "' needs port '" + port.name + "' (" + port.type_name + ")");
    }
    const std::string where = "port '" + port.name + "' of '" + id + "'";
    if (port.raw_text) {
      b.literal = std::make_shared<TypedEntry<std::string>>(text);
      b.entry = b.literal.get();
      if (port.script) b.program = parseScript(el, port.name, text);
    } else if (blackboardKey(text, port.name, b.key)) {
      if (b.key.empty()) throw error(&el, where + ": empty blackboard key '{}'");
      Entry* entry = nullptr;
      try {
        entry = &bb.getOrCreate(b.key, port.make_entry);
      } catch (const LogicError& e) {
        throw error(&el, where + ": " + e.what());
      }
      if (entry->type() != *port.type)
        throw error(&el, where + " is " + port.type_name + ", but blackboard entry '" + b.key + "' holds " +
                             entry->typeName());
      b.entry = entry;
    } else {
      if (port.direction != PortDirection::Input)
        throw error(&el, where + " is an output: it needs a blackboard key like {" + port.name + "}, not '" + text + "'");
      if (!port.literal_allowed)
        throw error(&el, where + " has type " + port.type_name + ", which has no literal form: use a {key}");
      b.literal = port.make_entry();
      const auto named = factory_.scriptingEnums().find(std::string(trimmed(text)));
      const bool by_name = named != factory_.scriptingEnums().end() && b.literal->fromNumber(named->second);
      if (!by_name && !b.literal->assignFromText(text))
        throw error(&el, where + ": '" + text + "' is not a " + port.type_name);
      b.entry = b.literal.get();
    }
    out.push_back(std::move(b));
  }
  return out;
}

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
