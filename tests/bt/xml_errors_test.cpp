// Every XML error names the file and the line of the offending element.
#include <catch2/catch.hpp>

#include "common/input_error.hpp"
#include "scripted_nodes.hpp"
#include "support/temp_dir.hpp"

namespace {

struct Case {
  const char* what;
  std::string xml;
  int line;
  const char* message;
};

const std::string kHead = "<root BTCPP_format=\"4\" main_tree_to_execute=\"Main\">\n";

}  // namespace

TEST_CASE("XML errors carry the file and line") {
  const std::vector<Case> cases = {
      // tinyxml2 reports a mismatched end tag at the line of the element it closes wrongly.
      {"malformed", kHead + "<BehaviorTree ID=\"Main\">\n<Sequence>\n</Fallback>\n</BehaviorTree></root>", 3,
       "malformed XML"},
      {"unknown node", kHead + "<BehaviorTree ID=\"Main\">\n<Sequence>\n<Sequense/>\n</Sequence></BehaviorTree></root>",
       4, "did you mean 'Sequence'"},
      {"control without children", kHead + "<BehaviorTree ID=\"Main\">\n<Fallback/>\n</BehaviorTree></root>", 3,
       "at least one child"},
      {"decorator with two children",
       kHead + "<BehaviorTree ID=\"Main\">\n<Inverter>\n<AlwaysSuccess/><AlwaysFailure/></Inverter>\n</BehaviorTree></root>",
       3, "exactly one child"},
      {"leaf with children",
       kHead + "<BehaviorTree ID=\"Main\">\n<Sequence>\n<AlwaysSuccess><AlwaysFailure/></AlwaysSuccess>\n</Sequence></BehaviorTree></root>",
       4, "cannot have children"},
      {"tree without ID", kHead + "<BehaviorTree ID=\"Main\"><AlwaysSuccess/></BehaviorTree>\n<BehaviorTree>\n"
                                  "<AlwaysSuccess/></BehaviorTree></root>",
       3, "without an ID attribute (the file has several)"},
      {"main tree missing", "<root BTCPP_format=\"4\" main_tree_to_execute=\"Nope\">\n<BehaviorTree ID=\"Main\">"
                            "<AlwaysSuccess/></BehaviorTree></root>",
       1, "names no <BehaviorTree>"},
      {"subtree ID missing", kHead + "<BehaviorTree ID=\"Main\">\n<Sequence>\n<SubTree ID=\"Other\"/>\n"
                                     "</Sequence></BehaviorTree></root>",
       4, "no <BehaviorTree> has that ID"},
      {"subtree recursion", kHead + "<BehaviorTree ID=\"Main\"><SubTree ID=\"A\"/></BehaviorTree>\n"
                                    "<BehaviorTree ID=\"A\">\n<Sequence><SubTree ID=\"B\"/></Sequence></BehaviorTree>\n"
                                    "<BehaviorTree ID=\"B\">\n<SubTree ID=\"A\"/>\n</BehaviorTree></root>",
       6, "Main -> A -> B -> A"},
      {"two root nodes", kHead + "<BehaviorTree ID=\"Main\">\n<AlwaysSuccess/><AlwaysFailure/></BehaviorTree></root>", 2,
       "exactly one root node"},
      {"format 3", "<root BTCPP_format=\"3\">\n<BehaviorTree ID=\"Main\"><AlwaysSuccess/></BehaviorTree></root>", 1,
       "only version 4"},
      {"undeclared port", kHead + "<BehaviorTree ID=\"Main\">\n<Repeat num_cycles=\"2\" speed=\"3\">\n"
                                  "<AlwaysSuccess/></Repeat></BehaviorTree></root>",
       3, "no port 'speed'"},
      {"missing port", kHead + "<BehaviorTree ID=\"Main\">\n<Repeat>\n<AlwaysSuccess/></Repeat></BehaviorTree></root>",
       3, "needs port 'num_cycles'"},
      {"bad literal", kHead + "<BehaviorTree ID=\"Main\">\n<Timeout msec=\"fast\">\n<AlwaysSuccess/></Timeout>"
                              "</BehaviorTree></root>",
       3, "'fast' is not a int"},
      {"unknown underscore attribute", kHead + "<BehaviorTree ID=\"Main\">\n<AlwaysSuccess _skipWhen=\"x\"/>\n"
                                      "</BehaviorTree></root>",
       3, "not supported"},
      {"explicit tag category", kHead + "<BehaviorTree ID=\"Main\">\n<Condition ID=\"AlwaysSuccess\"/>\n"
                                        "</BehaviorTree></root>",
       3, "registered as Action"},
      {"duplicate tree", kHead + "<BehaviorTree ID=\"Main\"><AlwaysSuccess/></BehaviorTree>\n<BehaviorTree ID=\"Main\">"
                                 "<AlwaysSuccess/></BehaviorTree></root>",
       3, "a second"},
      {"several trees, no main", "<root BTCPP_format=\"4\">\n<BehaviorTree ID=\"A\"><AlwaysSuccess/></BehaviorTree>"
                                 "<BehaviorTree ID=\"B\"><AlwaysSuccess/></BehaviorTree></root>",
       1, "no main_tree_to_execute"},
      {"empty text", "", 0, "malformed XML"},
  };
  bt::Factory factory;
  for (const Case& c : cases) {
    INFO(c.what);
    try {
      factory.createTreeFromText(c.xml, "trees/t.xml");
      FAIL("no error");
    } catch (const common::InputError& e) {
      CHECK(e.where().file == "trees/t.xml");
      CHECK(e.where().line == c.line);
      CHECK_THAT(e.what(), Catch::Contains(c.message));
      CHECK(std::string(e.what()).find('\n') == std::string::npos);
    }
  }
}

TEST_CASE("createTreeFromFile names the file and accepts Groot2 extras") {
  test_support::TempDir dir;
  const std::string good = dir.write("good.xml", R"(<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4" main_tree_to_execute="Main">
  <!-- a comment -->
  <BehaviorTree ID="Main" _description="top">
    <Sequence name="steps" _description="does things">
      <Action ID="AlwaysSuccess" name="first"/>
      <SubTree ID="Other" name="more"/>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="Other"><AlwaysSuccess/></BehaviorTree>
  <TreeNodesModel><Action ID="Anything"><input_port name="x"/></Action></TreeNodesModel>
</root>)");
  bt::Factory factory;
  bt::Tree tree = factory.createTreeFromFile(good);
  CHECK(tree.nodes().size() == 4);
  CHECK(tree.nodes()[1]->path() == "Main/steps/first");
  CHECK(tree.nodes()[3]->path() == "Main/steps/more/AlwaysSuccess");
  CHECK(tree.tickOnce() == bt::Status::Success);

  const std::string bad = dir.write("bad.xml", "<root BTCPP_format=\"4\">\n<BehaviorTree ID=\"Main\">\n<Nope/>\n"
                                               "</BehaviorTree></root>");
  try {
    factory.createTreeFromFile(bad);
    FAIL("no error");
  } catch (const common::InputError& e) {
    CHECK(e.where().file == bad);
    CHECK(e.where().line == 3);
  }
  CHECK_THROWS_AS(factory.createTreeFromFile(dir.file("missing.xml")), common::InputError);
}

TEST_CASE("Sibling nodes with the same name get distinct paths") {
  bt::Factory factory;
  bt::Tree tree = factory.createTreeFromText(
      bt_test::xmlTree("<Sequence><AlwaysSuccess/><AlwaysSuccess/><AlwaysFailure/></Sequence>"));
  CHECK(tree.nodes()[1]->path() == "Main/Sequence/AlwaysSuccess#0");
  CHECK(tree.nodes()[2]->path() == "Main/Sequence/AlwaysSuccess#1");
  CHECK(tree.nodes()[3]->path() == "Main/Sequence/AlwaysFailure");
}

TEST_CASE("Registering a node ID twice is a programming error") {
  bt::Factory factory;
  factory.registerSimpleAction("Go", [](bt::Node&) { return bt::Status::Success; });
  CHECK_THROWS_AS(factory.registerSimpleAction("Go", [](bt::Node&) { return bt::Status::Success; }), std::logic_error);
  CHECK_THROWS_AS(factory.registerSimpleAction("Sequence", [](bt::Node&) { return bt::Status::Success; }),
                  std::logic_error);
}
