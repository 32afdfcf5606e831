#pragma once
// Builds a Tree from BehaviorTree.CPP v4 XML (private to lib/bt).
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "bt/factory.hpp"
#include "common/input_error.hpp"

namespace tinyxml2 {
class XMLDocument;
class XMLElement;
}

namespace bt {
namespace script {
class Program;
class SyntaxError;
}  // namespace script

/// The most nodes a tree may expand to, SubTree copies included.
inline constexpr std::size_t kMaxTreeNodes = 100000;
/// How deep <include> may nest (a file including a file including ...).
inline constexpr int kMaxIncludeDepth = 16;
/// The ID given to a lone <BehaviorTree> without one.
inline constexpr const char* kLoneTreeId = "MainTree";

class TreeBuilder {
 public:
  TreeBuilder(const Factory& factory, std::string source);
  ~TreeBuilder();
  /// `main_tree` (if not empty) overrides the file's main_tree_to_execute.
  Tree build(const std::string& xml, const std::string& main_tree = "");

 private:
  common::InputError error(const tinyxml2::XMLElement* at, const std::string& message) const;
  /// Parses one file (the top one or an <include>d one) and collects its trees.
  const tinyxml2::XMLElement& load(const std::string& xml, const std::string& source, int depth);
  void include(const tinyxml2::XMLElement& el, int depth);
  void collectTrees(const tinyxml2::XMLElement& root, int depth);
  void checkModel(const tinyxml2::XMLElement& model) const;
  std::string chooseMainTree(const tinyxml2::XMLElement& root, const std::string& main_tree) const;
  const tinyxml2::XMLElement& treeRootElement(const tinyxml2::XMLElement& behavior_tree) const;
  Node& buildNode(const tinyxml2::XMLElement& el, Blackboard& bb, const std::string& path);
  Node& buildSubTree(const tinyxml2::XMLElement& el, Blackboard& bb, const std::string& path);
  void buildChildren(const tinyxml2::XMLElement& el, Node& parent, Blackboard& bb);
  std::vector<PortBinding> bindPorts(const tinyxml2::XMLElement& el, const NodeManifest& manifest, Blackboard& bb) const;
  Node& adopt(std::unique_ptr<Node> node);
  void attachScripts(const tinyxml2::XMLElement& el, Node& node);
  std::shared_ptr<script::Program> parseScript(const tinyxml2::XMLElement& el, const std::string& attribute,
                                               const std::string& text) const;
  /// file:line:column of the script error inside the attribute's text.
  common::InputError scriptError(const tinyxml2::XMLElement& el, const std::string& attribute,
                                 const script::SyntaxError& e) const;
  NodeConfig baseConfig(const tinyxml2::XMLElement& el, const std::string& id, const std::string& path, Blackboard& bb);

  const Factory& factory_;
  std::string source_;
  Tree tree_;
  std::vector<std::unique_ptr<tinyxml2::XMLDocument>> docs_;
  std::map<const tinyxml2::XMLDocument*, std::string> doc_source_;
  std::map<const tinyxml2::XMLDocument*, std::string> doc_text_;
  struct PendingScript {
    script::Program* program;
    Node* node;
    const tinyxml2::XMLElement* element;
    std::string attribute;
  };
  std::vector<PendingScript> scripts_;  // bound once the whole tree exists
  std::vector<std::string> including_;  // canonical paths of the files being read, to catch include cycles
  std::map<std::string, const tinyxml2::XMLElement*> trees_;
  std::vector<std::string> expanding_;  // SubTree IDs on the current path, to catch recursion
};

/// The name a node shows in paths and pictures: its `name` attribute, else its ID.
std::string displayName(const tinyxml2::XMLElement& el);

}  // namespace bt
