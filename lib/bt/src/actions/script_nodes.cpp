#include "bt/builtin_leaves.hpp"

namespace bt {

Status ScriptNode::onTick() {
  code_->evaluate();
  return Status::Success;
}

Status ScriptConditionNode::tick() { return code_->evaluateBool() ? Status::Success : Status::Failure; }

}  // namespace bt
