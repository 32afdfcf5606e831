// The file rules of BehaviorTree.CPP 4.x: which tree is the main one, <include>, <TreeNodesModel>.
#include <catch2/catch.hpp>

#include "common/input_error.hpp"
#include "scripted_nodes.hpp"
#include "support/temp_dir.hpp"

using Catch::Matchers::Contains;

namespace {

/// The error createTreeFromText/File throws, or "" if none.
template <class F>
common::InputError errorOf(F&& build) {
  try {
    build();
  } catch (const common::InputError& e) {
    return e;
  }
  FAIL("no error");
  return common::InputError({}, "");
}

}  // namespace

TEST_CASE("A lone <BehaviorTree> needs no ID and is the main tree") {
  bt::Factory factory;
  bt::Tree tree = factory.createTreeFromText(R"(<root BTCPP_format="4"><BehaviorTree><AlwaysFailure/></BehaviorTree></root>)");
  CHECK(tree.mainTreeId() == "MainTree");
  CHECK(tree.nodes()[0]->path() == "MainTree/AlwaysFailure");
  CHECK(tree.tickOnce() == bt::Status::Failure);
}

TEST_CASE("The main tree: main_tree_to_execute, else the only tree, else the caller's choice") {
  bt::Factory factory;
  const std::string two = "<root BTCPP_format=\"4\">\n<BehaviorTree ID=\"A\"><AlwaysSuccess/></BehaviorTree>\n"
                          "<BehaviorTree ID=\"B\"><AlwaysFailure/></BehaviorTree></root>";
  const auto e = errorOf([&] { factory.createTreeFromText(two, "t.xml"); });
  CHECK(e.where().line == 1);
  CHECK_THAT(e.what(), Contains("several <BehaviorTree> (A, B)") && Contains("--main"));
  CHECK(factory.createTreeFromText(two, "t.xml", "B").tickOnce() == bt::Status::Failure);
  CHECK(factory.createTreeFromText(two, "t.xml", "A").tickOnce() == bt::Status::Success);
  CHECK_THAT(errorOf([&] { factory.createTreeFromText(two, "t.xml", "C"); }).what(),
             Contains("no <BehaviorTree ID=\"C\">") && Contains("(trees: A, B)"));
  // The caller's choice overrides the file's.
  const std::string chosen = "<root BTCPP_format=\"4\" main_tree_to_execute=\"A\">" + two.substr(two.find('\n'));
  CHECK(factory.createTreeFromText(chosen).tickOnce() == bt::Status::Success);
  CHECK(factory.createTreeFromText(chosen, "t.xml", "B").tickOnce() == bt::Status::Failure);
}

TEST_CASE("<include path> is relative to the including file, with cycle and depth checks") {
  test_support::TempDir dir;
  std::filesystem::create_directories(dir.path() / "sub");
  dir.write("sub/leaf.xml", R"(<root BTCPP_format="4"><BehaviorTree ID="Leaf"><AlwaysFailure/></BehaviorTree></root>)");
  dir.write("sub/mid.xml", R"(<root BTCPP_format="4"><include path="leaf.xml"/>
<BehaviorTree ID="Mid"><Inverter><SubTree ID="Leaf"/></Inverter></BehaviorTree></root>)");
  const std::string top = dir.write("top.xml", R"(<root BTCPP_format="4" main_tree_to_execute="Main">
  <include path="sub/mid.xml"/>
  <BehaviorTree ID="Main"><Sequence><SubTree ID="Mid"/><SubTree ID="Leaf"/></Sequence></BehaviorTree>
</root>)");
  bt::Factory factory;
  bt::Tree tree = factory.createTreeFromFile(top);
  CHECK(tree.tickOnce() == bt::Status::Failure);
  CHECK(tree.nodes()[1]->counts().successes == 1);  // Mid: the inverted Leaf

  // An error inside an included file names that file and its line.
  dir.write("sub/bad.xml", "<root BTCPP_format=\"4\">\n<BehaviorTree ID=\"Bad\">\n<Nope/></BehaviorTree></root>");
  const std::string uses_bad = dir.write("uses_bad.xml", R"(<root BTCPP_format="4" main_tree_to_execute="M">
<include path="sub/bad.xml"/><BehaviorTree ID="M"><SubTree ID="Bad"/></BehaviorTree></root>)");
  auto e = errorOf([&] { factory.createTreeFromFile(uses_bad); });
  CHECK_THAT(e.where().file, Contains("sub/bad.xml"));
  CHECK(e.where().line == 3);

  dir.write("a.xml", "<root BTCPP_format=\"4\">\n<include path=\"b.xml\"/><BehaviorTree ID=\"A\"><AlwaysSuccess/></BehaviorTree></root>");
  dir.write("b.xml", "<root BTCPP_format=\"4\">\n\n<include path=\"a.xml\"/><BehaviorTree ID=\"B\"><AlwaysSuccess/></BehaviorTree></root>");
  e = errorOf([&] { factory.createTreeFromFile(dir.file("a.xml")); });
  CHECK_THAT(e.what(), Contains("<include> cycle"));
  CHECK_THAT(e.where().file, Contains("b.xml"));
  CHECK(e.where().line == 3);

  // A chain of 17 distinct files: one more than the bound.
  for (int i = 0; i <= 17; ++i)
    dir.write("d" + std::to_string(i) + ".xml", "<root BTCPP_format=\"4\"><include path=\"d" + std::to_string(i + 1) +
                                                    ".xml\"/><BehaviorTree ID=\"D" + std::to_string(i) +
                                                    "\"><AlwaysSuccess/></BehaviorTree></root>");
  CHECK_THAT(errorOf([&] { factory.createTreeFromFile(dir.file("d0.xml"), "D0"); }).what(),
             Contains("more than 16 files deep"));

  e = errorOf([&] {
    factory.createTreeFromFile(dir.write("missing.xml", "<root BTCPP_format=\"4\">\n<include path=\"nope.xml\"/>"
                                                        "<BehaviorTree><AlwaysSuccess/></BehaviorTree></root>"));
  });
  CHECK(e.where().line == 2);
  CHECK_THAT(e.what(), Contains("no such file"));
  CHECK_THAT(errorOf([&] {
               factory.createTreeFromText("<root BTCPP_format=\"4\"><include ros_pkg=\"p\" path=\"x.xml\"/></root>");
             }).what(),
             Contains("ros_pkg"));
}

TEST_CASE("<TreeNodesModel> is checked against the registered ports") {
  bt::Factory factory;
  factory.registerSimpleAction("Move", [](bt::Node&) { return bt::Status::Success; },
                               {bt::InputPort<double>("speed"), bt::OutputPort<double>("done")});
  const auto withModel = [](const std::string& model) {
    return "<root BTCPP_format=\"4\">\n<BehaviorTree><Move speed=\"1\" done=\"{d}\"/></BehaviorTree>\n"
           "<TreeNodesModel>\n" + model + "</TreeNodesModel></root>";
  };
  // Agreeing models, and nodes that are not registered (a palette may hold more), are accepted.
  CHECK_NOTHROW(factory.createTreeFromText(withModel(
      "<Action ID=\"Move\"><input_port name=\"speed\" type=\"double\"/><output_port name=\"done\"/></Action>\n"
      "<Condition ID=\"Elsewhere\"><input_port name=\"x\"/></Condition><SubTree ID=\"S\"/>")));
  const struct {
    std::string model;
    int line;
    const char* message;
  } cases[] = {
      {"<Action ID=\"Move\">\n<input_port name=\"sped\"/></Action>", 5, "'Move' has no port 'sped' (declared: speed, done)"},
      {"<Action ID=\"Move\"><input_port name=\"done\"/></Action>", 4, "port 'done' of 'Move' is declared as output_port"},
      {"<Condition ID=\"Move\"/>", 4, "registered as Action"},
      {"<Action/>", 4, "without an ID"},
      {"<Thing ID=\"Move\"/>", 4, "unexpected <Thing>"},
  };
  for (const auto& c : cases) {
    INFO(c.model);
    const auto e = errorOf([&] { factory.createTreeFromText(withModel(c.model), "m.xml"); });
    CHECK(e.where().file == "m.xml");
    CHECK(e.where().line == c.line);
    CHECK_THAT(e.what(), Contains(c.message));
  }
}
