#pragma once
// Builds a Tree from BehaviorTree.CPP v4 XML (private to lib/bt).
#include <map>
#include <string>
#include <vector>

#include "bt/factory.hpp"
#include "common/input_error.hpp"

namespace tinyxml2 {
class XMLElement;
}

namespace bt {

/// The most nodes a tree may expand to, SubTree copies included.
inline constexpr std::size_t kMaxTreeNodes = 100000;

class TreeBuilder {
 public:
  TreeBuilder(const Factory& factory, std::string source) : factory_(factory), source_(std::move(source)) {}
  Tree build(const std::string& xml);

 private:
  common::InputError error(const tinyxml2::XMLElement* at, const std::string& message) const;
  void collectTrees(const tinyxml2::XMLElement& root);
  const tinyxml2::XMLElement& treeRootElement(const tinyxml2::XMLElement& behavior_tree) const;
  Node& buildNode(const tinyxml2::XMLElement& el, Blackboard& bb, const std::string& path);
  Node& buildSubTree(const tinyxml2::XMLElement& el, Blackboard& bb, const std::string& path);
  void buildChildren(const tinyxml2::XMLElement& el, Node& parent, Blackboard& bb);
  std::vector<PortBinding> bindPorts(const tinyxml2::XMLElement& el, const NodeManifest& manifest, Blackboard& bb) const;
  Node& adopt(std::unique_ptr<Node> node);
  NodeConfig baseConfig(const tinyxml2::XMLElement& el, const std::string& id, const std::string& path, Blackboard& bb);

  const Factory& factory_;
  std::string source_;
  Tree tree_;
  std::map<std::string, const tinyxml2::XMLElement*> trees_;
  std::vector<std::string> expanding_;  // SubTree IDs on the current path, to catch recursion
};

/// The name a node shows in paths and pictures: its `name` attribute, else its ID.
std::string displayName(const tinyxml2::XMLElement& el);

}  // namespace bt
