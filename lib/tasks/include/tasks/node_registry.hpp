#pragma once
// Trees outside an experiment (`harness tree`, `harness validate TREE.xml`): a tree file does not name its
// task, so it is checked against each task's own nodes (Task::registerNodes), the registry a run uses.
#include <functional>
#include <string>

#include "bt/factory.hpp"

namespace tasks {

/// Registers the leaf nodes of every known task (registerTask included) in `factory`: enough to build and
/// draw any task's tree, not to tick it.
void registerTaskNodes(bt::Factory& factory);

/// Builds an experiment's tree against the nodes `register_nodes` puts in a fresh factory (its task's
/// register<Task>Nodes without a context). Throws common::InputError naming the tree file and line.
void checkTaskTree(const std::string& path, const std::function<void(bt::Factory&)>& register_nodes);

/// Checks that the tree file builds against the nodes of one task. Throws common::InputError naming the
/// file (and line) when it builds against none: the error of the tree against all tasks' nodes, or, when only
/// the union of them builds it, that it mixes the nodes of several tasks (a run would reject it).
void validateTreeFile(const std::string& path, const std::string& main_tree = "");

}  // namespace tasks
