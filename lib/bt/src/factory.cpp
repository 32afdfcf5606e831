#include "bt/factory.hpp"

#include <iostream>
#include <stdexcept>

#include "bt/builtin_leaves.hpp"

#include "common/json_file.hpp"
#include "tree_builder.hpp"

namespace bt {
namespace {

class AlwaysSuccessNode final : public SyncActionNode {
 public:
  using SyncActionNode::SyncActionNode;

 private:
  Status onTick() override { return Status::Success; }
};

class AlwaysFailureNode final : public SyncActionNode {
 public:
  using SyncActionNode::SyncActionNode;

 private:
  Status onTick() override { return Status::Failure; }
};

}  // namespace

Factory::Factory() {
  registerNodeType<SequenceNode>("Sequence");
  registerNodeType<SequenceWithMemoryNode>("SequenceWithMemory");
  registerNodeType<ReactiveSequenceNode>("ReactiveSequence");
  registerNodeType<FallbackNode>("Fallback");
  registerNodeType<ReactiveFallbackNode>("ReactiveFallback");
  registerNodeType<ParallelNode>("Parallel");
  registerNodeType<InverterNode>("Inverter");
  registerNodeType<ForceSuccessNode>("ForceSuccess");
  registerNodeType<ForceFailureNode>("ForceFailure");
  registerNodeType<RetryNode>("RetryUntilSuccessful");
  registerNodeType<RepeatNode>("Repeat");
  registerNodeType<TimeoutNode>("Timeout");
  registerNodeType<AlwaysSuccessNode>("AlwaysSuccess");
  registerNodeType<AlwaysFailureNode>("AlwaysFailure");

  registerNodeType<AsyncSequenceNode>("AsyncSequence");
  registerNodeType<AsyncFallbackNode>("AsyncFallback");
  registerNodeType<ParallelAllNode>("ParallelAll");
  registerNodeType<IfThenElseNode>("IfThenElse");
  registerNodeType<WhileDoElseNode>("WhileDoElse");
  registerNodeType<TryCatchNode>("TryCatch");
  for (int cases = 2; cases <= 6; ++cases)
    registerManifest({"Switch" + std::to_string(cases), NodeCategory::Control, SwitchNode::portsFor(cases),
                      [cases](const std::string& name, const NodeConfig& config) -> std::unique_ptr<Node> {
                        return std::make_unique<SwitchNode>(name, config, cases);
                      },
                      {}});
  NodeManifest star = manifests_.at("SequenceWithMemory");
  star.id = "SequenceStar";
  star.deprecated_use = "SequenceWithMemory";
  registerManifest(std::move(star));

  registerNodeType<KeepRunningUntilFailureNode>("KeepRunningUntilFailure");
  registerNodeType<DelayNode>("Delay");
  registerNodeType<RunOnceNode>("RunOnce");
  registerNodeType<LoopNode<int>>("LoopInt");
  registerNodeType<LoopNode<double>>("LoopDouble");
  registerNodeType<LoopNode<bool>>("LoopBool");
  registerNodeType<LoopNode<std::string>>("LoopString");
  registerNodeType<PreconditionNode>("Precondition");
  registerNodeType<EntryUpdatedNode>("SkipUnlessUpdated", Status::Skipped);
  registerNodeType<EntryUpdatedNode>("WaitValueUpdate", Status::Running);

  registerNodeType<ScriptNode>("Script");
  registerNodeType<ScriptConditionNode>("ScriptCondition");
  registerNodeType<SetBlackboardNode>("SetBlackboard");
  registerNodeType<UnsetBlackboardNode>("UnsetBlackboard");
  registerNodeType<SleepNode>("Sleep");
  registerNodeType<WasEntryUpdatedNode>("WasEntryUpdated");
}

void Factory::registerScriptingEnum(const std::string& name, int value) {
  if (name.empty()) throw std::logic_error("bt::Factory: empty enum name");
  enums_[name] = value;
}

void Factory::warn(const std::string& line) const {
  if (warn_) warn_(line);
  else std::cerr << line << '\n';
}

void Factory::registerManifest(NodeManifest manifest) {
  if (manifest.id.empty()) throw std::logic_error("bt::Factory: empty node ID");
  if (manifest.id == "SubTree" || manifest.id == "root" || manifest.id == "BehaviorTree")
    throw std::logic_error("bt::Factory: '" + manifest.id + "' is reserved by the XML format");
  if (!manifest.builder) throw std::logic_error("bt::Factory: node '" + manifest.id + "' has no builder");
  const std::string id = manifest.id;
  if (!manifests_.emplace(id, std::move(manifest)).second)
    throw std::logic_error("bt::Factory: node ID '" + id + "' is already registered");
}

void Factory::registerSimpleAction(const std::string& id, TickFunction fn, PortsList ports) {
  if (!fn) throw std::logic_error("bt::Factory: empty function for '" + id + "'");
  registerManifest({id, NodeCategory::Action, std::move(ports),
                    [fn](const std::string& name, const NodeConfig& config) -> std::unique_ptr<Node> {
                      return std::make_unique<SimpleActionNode>(name, config, fn);
                    },
                    {}});
}

void Factory::registerSimpleCondition(const std::string& id, TickFunction fn, PortsList ports) {
  if (!fn) throw std::logic_error("bt::Factory: empty function for '" + id + "'");
  registerManifest({id, NodeCategory::Condition, std::move(ports),
                    [fn](const std::string& name, const NodeConfig& config) -> std::unique_ptr<Node> {
                      return std::make_unique<SimpleConditionNode>(name, config, fn);
                    },
                    {}});
}

const NodeManifest* Factory::manifest(const std::string& id) const {
  const auto it = manifests_.find(id);
  return it == manifests_.end() ? nullptr : &it->second;
}

Tree Factory::createTreeFromText(const std::string& xml, const std::string& source, const std::string& main_tree) const {
  return TreeBuilder(*this, source).build(xml, main_tree);
}

Tree Factory::createTreeFromFile(const std::string& path, const std::string& main_tree) const {
  return createTreeFromText(common::readTextFile(path), path, main_tree);
}

}  // namespace bt
