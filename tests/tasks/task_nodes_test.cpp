// The task leaves (peg-ring and wiping) reach their task only through the context given at registration:
// registered without one (as `harness tree` and `harness validate` do), every leaf builds from XML and
// refuses to tick with a logic error naming the node.
#include <catch2/catch.hpp>

#include <set>

#include "bt/factory.hpp"
#include "tasks/node_registry.hpp"

namespace {

/// A one-leaf tree; every required input port gets a 2-vector literal (the only type the leaves read).
std::string oneLeafTree(const bt::NodeManifest& m) {
  std::string attrs;
  for (const bt::PortInfo& p : m.ports)
    if (p.direction != bt::PortDirection::Output && !p.default_value && !p.default_text) attrs += " " + p.name + "=\"0;0\"";
  return R"(<root BTCPP_format="4" main_tree_to_execute="Main"><BehaviorTree ID="Main"><)" + m.id + " name=\"leaf\"" +
         attrs + "/></BehaviorTree></root>";
}

}  // namespace

TEST_CASE("Task leaves without a task context build but refuse to tick") {
  bt::Factory builtin;
  bt::Factory factory;
  tasks::registerTaskNodes(factory);
  std::set<std::string> leaves;
  for (const auto& [id, m] : factory.manifests()) {
    if (builtin.manifest(id) != nullptr) continue;
    INFO(id);
    leaves.insert(id);
    CHECK((m.category == bt::NodeCategory::Action || m.category == bt::NodeCategory::Condition));
    bt::Tree tree = factory.createTreeFromText(oneLeafTree(m));
    CHECK_THROWS_WITH(tree.tickOnce(), Catch::Contains("Main/leaf") && Catch::Contains("without a task context"));
  }
  // Both tasks' leaves are there (peg-ring Fig. 9, wiping).
  for (const char* id : {"AtApproachPose", "MoveToApproach", "Insert", "WatchForce", "InsertionSucceeded",
                         "PredictAndRealign", "LocateCentre", "PlaceAndRetract", "TableClean", "PlanStroke", "TransferToStroke",
                         "OnTrack", "Wipe", "ReturnToTrack", "LeaveTable"})
    CHECK(leaves.count(id) == 1);
}
