// The file rules of BehaviorTree.CPP 4.x: parsing, <include>, the main tree, <TreeNodesModel>.
#include "tree_builder.hpp"

#include <algorithm>
#include <filesystem>

#include "common/json_file.hpp"
#include "tree_builder_util.hpp"

namespace bt {
using namespace builder;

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


}  // namespace bt
