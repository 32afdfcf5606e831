#include "tasks/node_registry.hpp"

#include "common/input_error.hpp"
#include "tasks/task.hpp"

namespace tasks {

void registerTaskNodes(bt::Factory& factory) {
  for (const auto& name : taskNames()) findTask(name).registerNodes(factory);
}

void checkTaskTree(const std::string& path, const std::function<void(bt::Factory&)>& register_nodes) {
  bt::Factory factory;
  register_nodes(factory);
  factory.createTreeFromFile(path);
}

void validateTreeFile(const std::string& path, const std::string& main_tree) {
  for (const auto& name : taskNames()) {
    bt::Factory factory;
    findTask(name).registerNodes(factory);
    try {
      factory.createTreeFromFile(path, main_tree);
      return;
    } catch (const common::InputError&) {  // not this task's tree; the union below says why
    }
  }
  bt::Factory all;
  registerTaskNodes(all);
  all.createTreeFromFile(path, main_tree);  // throws the error that names the file and line
  throw common::InputError({path, 0, 0, ""},
                           "the tree uses the nodes of several tasks; an experiment's tree may use only its task's");
}

}  // namespace tasks
