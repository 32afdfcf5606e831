#pragma once
// The one way a task's BT leaves reach the task: a context pointer given to the Factory at registration
// and passed to every node's constructor (bt::Factory::registerNodeType<T>(id, &context)).
//
//   class Insert final : public tasks::ContextNode<bt::StatefulActionNode, PegRingContext> { ... };
//   factory.registerNodeType<Insert>("Insert", &context);
#include <string>

#include "bt/node.hpp"
#include "bt/status.hpp"

namespace tasks {

/// A node of category `Base` (bt::ConditionNode, bt::SyncActionNode, bt::StatefulActionNode, ...) acting
/// on a `Context` owned by the task's runner, which outlives the tree. Registered with a null context,
/// the node can be built (to validate or render a tree file) but throws bt::LogicError when ticked.
template <class Base, class Context>
class ContextNode : public Base {
 public:
  ContextNode(const std::string& name, const bt::NodeConfig& config, Context* context)
      : Base(name, config), context_(context) {}

 protected:
  Context& ctx() const {
    if (context_ == nullptr) throw bt::LogicError(this->path() + ": task node ticked without a task context");
    return *context_;
  }

 private:
  Context* context_;
};

}  // namespace tasks
