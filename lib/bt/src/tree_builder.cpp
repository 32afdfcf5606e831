#include "tree_builder.hpp"

#include <algorithm>
#include <filesystem>
#include <iostream>

#include "tree_builder_util.hpp"

namespace bt {
using namespace builder;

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
    p.program->setOrigin(p.node->config_.source, p.element->GetLineNum(), p.attribute);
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

}  // namespace bt
