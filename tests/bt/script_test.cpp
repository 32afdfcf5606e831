// The scripting language: evaluation against hand-computed values, the entries it creates, syntax errors at
// their exact place (script offset; file:line:column through the XML), and the pre/post-condition attributes.
#include <catch2/catch.hpp>

#include <sstream>

#include "bt/btlog.hpp"
#include "common/input_error.hpp"
#include "scripted_nodes.hpp"

using bt::Status;
using bt::script::Program;
using bt::script::Value;
using Catch::Matchers::Contains;

namespace {

Value run(const std::string& code, bt::Blackboard& bb, const bt::script::EnumTable& enums = {}) {
  auto p = Program::parse(code);
  p->bind(bb, enums);
  return p->evaluate();
}

std::string show(const Value& v) {
  switch (v.kind) {
    case Value::Kind::String: return "'" + v.text + "'";
    case Value::Kind::Bool: return v.number != 0.0 ? "true" : "false";
    case Value::Kind::Number: break;
  }
  std::ostringstream os;
  os << v.number;
  return os.str();
}

using bt_test::Fixture;

}  // namespace

TEST_CASE("Script expressions evaluate to hand-computed values") {
  const struct {
    const char* code;
    const char* expected;
  } cases[] = {
      {"1 + 2 * 3", "7"}, {"(1 + 2) * 3", "9"}, {"7 / 2", "3.5"}, {"-3 + 5", "2"}, {"2 - 3 - 4", "-5"},
      {"12 / 3 / 2", "2"}, {"- -4", "4"}, {"0x1F + 1", "32"}, {"1.5e2", "150"}, {".5 * 4", "2"},
      {"5 & 3", "1"}, {"5 | 3", "7"}, {"5 ^ 3", "6"}, {"~0", "-1"},
      {"2 > 1", "true"}, {"2 < 1", "false"}, {"2 >= 2", "true"}, {"2 <= 1.5", "false"}, {"1 == 1.0", "true"},
      {"1 != 1", "false"}, {"'abc' == 'abc'", "true"}, {"'abc' < 'abd'", "true"}, {"'3' == 3", "true"},
      {"true && false", "false"}, {"true || false", "true"}, {"!true", "false"}, {"not false", "true"},
      {"1 and 0", "false"}, {"0 or 2", "true"}, {"true == 1", "true"}, {"1 + 2 > 2 && 3 < 4", "true"},
      {"3 > 2 ? 'yes' : 'no'", "'yes'"}, {"0 ? 1 : 2 ? 3 : 4", "3"}, {"'a' .. 'b' .. 'c'", "'abc'"},
      {"'x=' .. 3", "'x=3'"}, {"'h' .. 2.5", "'h2.5'"}, {"1 .. 2", "'12'"}, {"'ok: ' .. (1 < 2)", "'ok: true'"},
      {"", "true"}, {";;", "true"}, {"1; 2; 3", "3"},
  };
  for (const auto& c : cases) {
    bt::Blackboard bb;
    INFO(c.code);
    CHECK(show(run(c.code, bb)) == c.expected);
  }
}

TEST_CASE("Assignments create typed entries and update existing ones") {
  bt::Blackboard bb;
  CHECK(show(run("a := 5; a += 2; a * 10", bb)) == "70");
  CHECK(bb.get<int>("a") == 7);  // an integer literal creates an int
  run("d := 1.0; d = d + 1; d -= 5; d *= -2; d /= 4", bb);
  CHECK(bb.get<double>("d") == 1.5);  // ((1 + 1 - 5) * -2) / 4
  run("s := 'x'; s += 'y'; s = s .. '!'", bb);
  CHECK(bb.get<std::string>("s") == "xy!");
  run("b := 3 > 2; nb := !b", bb);
  CHECK(bb.get<bool>("b"));
  CHECK_FALSE(bb.get<bool>("nb"));
  // Existing entries keep their type: a number into an int must be integral.
  bb.set("i", 3);
  run("i = i * 2", bb);
  CHECK(bb.get<int>("i") == 6);
  CHECK_THROWS_WITH(run("i = 2.5", bb), Contains("does not fit key 'i'"));
  bb.set("label", std::string("n"));
  run("label = 4", bb);  // numbers print into a string entry
  CHECK(bb.get<std::string>("label") == "4");
  // The root blackboard through '@', from a subtree's blackboard.
  bt::Blackboard root;
  bt::Blackboard sub(&root);
  run("@total := 2; @total += 3", sub);
  CHECK(root.get<int>("total") == 5);
  CHECK(sub.keys().empty());
}

TEST_CASE("Enums registered by name are numbers in scripts") {
  bt::Blackboard bb;
  const bt::script::EnumTable enums{{"RED", 1}, {"BLUE", 2}};
  CHECK(show(run("color := BLUE; color == 2 && color != RED", bb, enums)) == "true");
  CHECK(bb.get<int>("color") == 2);
  try {
    run("x := 1; RED = 3", bb, enums);
    FAIL("no error");
  } catch (const bt::script::SyntaxError& e) {
    CHECK(e.offset() == 8);
    CHECK_THAT(e.what(), Contains("is an enum name"));
  }
}

TEST_CASE("Script errors at run time are InputErrors naming the script (and, in a tree, its file and line)") {
  bt::Blackboard bb;
  bb.set("v", Eigen::Vector3d(1, 2, 3));
  CHECK_THROWS_WITH(run("'a' + 1", bb), Contains("'+' needs numbers, not the text 'a'"));
  CHECK_THROWS_WITH(run("1 / 0", bb), Contains("division by zero"));
  CHECK_THROWS_WITH(run("missing + 1", bb), Contains("no blackboard entry 'missing'"));
  CHECK_THROWS_WITH(run("'abc' ? 1 : 2", bb), Contains("not a condition"));
  CHECK_THROWS_WITH(run("1.5 & 1", bb), Contains("'&' needs integers"));
  CHECK_THROWS_AS(run("'x' < 2", bb), common::InputError);
  try {
    run("w := v", bb);
    FAIL("no error");
  } catch (const bt::script::SyntaxError& e) {
    CHECK(e.offset() == 5);
    CHECK_THAT(e.what(), Contains("holds Vector3d, which scripts cannot read"));
  }
}

TEST_CASE("Syntax errors name the exact offset") {
  const struct {
    std::string code;
    std::size_t offset;
    const char* message;
  } cases[] = {
      {"1 +", 3, "expected a value, found the end"},
      {"(1 + 2", 6, "expected ')'"},
      {"a := ", 5, "expected a value after the assignment"},
      {"1 < 2 < 3", 6, "chained comparison"},
      {"x := 'abc", 5, "closing quote"},
      {"3x + 1", 1, "a number runs into a name"},
      {"a b", 2, "expected ';'"},
      {"1 ? 2", 5, "expected ':'"},
      {"@ := 1", 0, "'@' must be followed"},
      {"1 + * 2", 4, "unexpected '*'"},
      {"x = and", 4, "found 'and'"},
      {"1e+", 0, "exponent"},
      {std::string(300, '(') + "1" + std::string(300, ')'), 200, "nests more than 200 deep"},
      {"x := 1" + [] {
         std::string s;
         for (int i = 0; i < 600; ++i) s += "+1";
         return s;
       }(), 6 + 2 * 499, "more than 500 operations deep"},
  };
  for (const auto& c : cases) {
    INFO(c.code);
    try {
      Program::parse(c.code);
      FAIL("no error");
    } catch (const bt::script::SyntaxError& e) {
      CHECK(e.offset() == c.offset);
      CHECK_THAT(e.what(), Contains(c.message));
    }
  }
}

TEST_CASE("A script's syntax error in XML names file, line and column") {
  Fixture fx;
  const auto errorOf = [&](const std::string& xml) {
    try {
      fx.factory.createTreeFromText(xml, "s.xml");
    } catch (const common::InputError& e) {
      return e;
    }
    FAIL("no error");
    return common::InputError({}, "");
  };
  // The error is on the second line of a two-line script: line 5, at the '*' (column 15).
  auto e = errorOf("<root BTCPP_format=\"4\">\n<BehaviorTree>\n  <Sequence>\n    <Script code=\"x := 1;\n"
                   "      y := x +* 2\"/>\n  </Sequence>\n</BehaviorTree></root>");
  CHECK(e.where().file == "s.xml");
  CHECK(e.where().line == 5);
  CHECK(e.where().column == 15);
  CHECK_THAT(e.what(), Contains("s.xml:5:15: code: unexpected '*'"));
  // Entities count as the one character they stand for: the error is at "&amp;", column 27.
  const std::string line = "  <ScriptCondition code=\"a &lt; &amp;\"/>";
  e = errorOf("<root BTCPP_format=\"4\">\n<BehaviorTree>\n" + line + "\n</BehaviorTree></root>");
  CHECK(e.where().line == 3);
  CHECK(e.where().column == static_cast<int>(line.find("&amp;")) + 1);
  // A pre-condition attribute, after others on the same line.
  const std::string pre = "<AlwaysSuccess name=\"a\" _skipIf=\"1 +\"/>";
  e = errorOf("<root BTCPP_format=\"4\"><BehaviorTree>\n" + pre + "\n</BehaviorTree></root>");
  CHECK(e.where().line == 2);
  CHECK(e.where().column == static_cast<int>(pre.find("1 +")) + 4);
  CHECK_THAT(e.what(), Contains("_skipIf: expected a value"));
  // A type error found when binding: the key's position.
  e = errorOf("<root BTCPP_format=\"4\"><BehaviorTree>\n<Sequence><Script code=\"n := 1\"/>"
              "<Script code=\"n += 'x'\"/></Sequence>\n</BehaviorTree></root>");
  CHECK(e.where().line == 2);
  CHECK_THAT(e.what(), Contains("key 'n' holds int, not a string"));
}

TEST_CASE("A script's run-time error in a tree names the node's file and line") {
  Fixture fx;
  bt::Tree tree = fx.factory.createTreeFromText(
      "<root BTCPP_format=\"4\">\n<BehaviorTree><Sequence>\n<Script code=\"y := 1\"/>\n"
      "<AlwaysSuccess _skipIf=\"y &gt; missing\"/></Sequence></BehaviorTree></root>", "r.xml");
  try {
    tree.tickOnce();
    FAIL("no error");
  } catch (const common::InputError& e) {
    CHECK(e.where().file == "r.xml");
    CHECK(e.where().line == 4);
    CHECK_THAT(e.what(), Contains("_skipIf: script 'y > missing': no blackboard entry 'missing'"));
  }
}

TEST_CASE("_failureIf, _successIf and _skipIf decide instead of a starting node") {
  struct Row {
    const char* attributes;
    Status result;
  };
  const Row rows[] = {
      {"_successIf=\"true\"", Status::Success}, {"_failureIf=\"1 == 1\"", Status::Failure},
      {"_successIf=\"true\" _failureIf=\"true\"", Status::Failure},  // _failureIf is checked first
      {"_skipIf=\"true\" _successIf=\"true\"", Status::Success},    // then _successIf, then _skipIf
      {"_skipIf=\"true\"", Status::Skipped}, {"_while=\"false\"", Status::Skipped},
      {"_successIf=\"false\" _failureIf=\"false\" _skipIf=\"false\" _while=\"true\"", Status::Running},
  };
  for (const Row& row : rows) {
    Fixture fx;
    INFO(row.attributes);
    bt::Tree tree = fx.make(std::string("<Act name=\"x\" ") + row.attributes + "/>");
    CHECK(tree.tickOnce() == row.result);
    CHECK(fx.script.count("start:x") == (row.result == Status::Running ? 1 : 0));
  }
  // Checked only when the node starts: a Running node is not stopped by _successIf turning true.
  Fixture fx;
  bt::Tree tree = fx.make(R"(<Sequence><Script code="done := false"/><Act name="x" _successIf="done"/></Sequence>)");
  CHECK(tree.tickOnce() == Status::Running);
  tree.blackboard().set("done", true);
  CHECK(tree.tickOnce() == Status::Running);
  CHECK(fx.script.count("run:x") == 1);
}

TEST_CASE("_while halts a running node when it turns false; the parent moves on") {
  Fixture fx;
  fx.script.steady["next"] = Status::Success;
  bt::Tree tree = fx.make(R"(<Sequence><Script code="go := true"/>
      <Act name="x" _while="go" _onHalted="halted := true"/><Act name="next"/></Sequence>)");
  CHECK(tree.tickOnce() == Status::Running);
  CHECK(tree.tickOnce() == Status::Running);
  tree.blackboard().set("go", false);
  CHECK(tree.tickOnce() == Status::Success);  // x skipped, next ran
  CHECK(fx.script.count("halt:x") == 1);
  CHECK(tree.blackboard().get<bool>("halted"));
  CHECK(fx.script.count("start:next") == 1);
}

TEST_CASE("_onSuccess, _onFailure, _post and _onHalted run when the node finishes or is halted") {
  Fixture fx;
  fx.script.script["a"] = {Status::Running, Status::Success};
  fx.script.steady["b"] = Status::Failure;
  bt::Tree tree = fx.make(R"(<Sequence>
      <Script code="ok := 0; bad := 0; n := 0; halted := false"/>
      <Fallback>
        <Act name="b" _onSuccess="ok += 1" _onFailure="bad += 1" _post="n += 1"/>
        <Act name="a" _onSuccess="ok += 10" _onFailure="bad += 10" _post="n += 1"/>
      </Fallback></Sequence>)");
  CHECK(tree.tickOnce() == Status::Running);
  CHECK(tree.blackboard().get<int>("n") == 1);  // b finished; a runs: no post-condition yet
  CHECK(tree.tickOnce() == Status::Success);
  CHECK(tree.blackboard().get<int>("ok") == 10);
  CHECK(tree.blackboard().get<int>("bad") == 1);
  CHECK(tree.blackboard().get<int>("n") == 2);

  Fixture halting;
  bt::Tree t2 = halting.make(R"(<ReactiveSequence><ScriptCondition code="!stop"/>
      <Act name="x" _onHalted="halted := true" _post="post := true"/></ReactiveSequence>)");
  t2.blackboard().set("stop", false);
  t2.blackboard().set("halted", false);
  t2.blackboard().set("post", false);
  CHECK(t2.tickOnce() == Status::Running);
  t2.blackboard().set("stop", true);
  CHECK(t2.tickOnce() == Status::Failure);
  CHECK(t2.blackboard().get<bool>("halted"));
  CHECK_FALSE(t2.blackboard().get<bool>("post"));  // halted is not finished
}

TEST_CASE("Scripts in a SubTree see remapped keys, _autoremap and the root's {@key}") {
  Fixture fx;
  bt::Tree tree = fx.factory.createTreeFromText(R"(<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main"><Sequence>
    <Script code="x := 1; y := 10; @seen := 0"/>
    <SubTree ID="Auto" _autoremap="true"/>
    <SubTree ID="Mapped" value="{y}"/>
  </Sequence></BehaviorTree>
  <BehaviorTree ID="Auto"><Script code="x += 1; @seen += 1"/></BehaviorTree>
  <BehaviorTree ID="Mapped"><Sequence><Script code="value *= 3; local := 5; @seen += 1"/>
    <ScriptCondition code="local == 5"/></Sequence></BehaviorTree>
</root>)");
  CHECK(tree.tickOnce() == Status::Success);
  CHECK(tree.blackboard().get<int>("x") == 2);
  CHECK(tree.blackboard().get<int>("y") == 30);
  CHECK(tree.blackboard().get<int>("seen") == 2);
  CHECK_FALSE(tree.blackboard().has("local"));  // the subtree's own key stays there
}

TEST_CASE("Ports read enum names and vectors as literals") {
  bt::Factory factory;
  factory.registerScriptingEnum("FAST", 3);
  int speed = 0;
  std::vector<double> weights;
  factory.registerSimpleAction(
      "Go",
      [&](bt::Node& n) {
        speed = n.getInput<int>("speed");
        weights = n.getInput<std::vector<double>>("weights");
        return Status::Success;
      },
      {bt::InputPort<int>("speed"), bt::InputPort<std::vector<double>>("weights")});
  factory.createTreeFromText(bt_test::xmlTree(R"(<Go speed="FAST" weights="0.5;1;-2"/>)")).tickOnce();
  CHECK(speed == 3);
  CHECK(weights == std::vector<double>{0.5, 1.0, -2.0});
  CHECK_THROWS_WITH(factory.createTreeFromText(bt_test::xmlTree(R"(<Go speed="SLOW" weights=""/>)")),
                    Contains("'SLOW' is not a int"));
}

TEST_CASE("The picture and the .btlog tree show scripts and the new control symbols") {
  Fixture fx;
  bt::Tree tree = fx.make(R"(<AsyncSequence><Script code="n := 1"/><Act name="x" _skipIf="n &gt; 2"/>
      <ParallelAll><AlwaysSuccess/></ParallelAll></AsyncSequence>)");
  const std::string dot = bt::toDot(tree, nullptr);
  CHECK_THAT(dot, Contains("→ async") && Contains("⇉ all") && Contains("n := 1") && Contains("_skipIf: n > 2"));
  const std::string xml = bt::btLogTreeXml(tree);
  CHECK_THAT(xml, Contains("<Script name=\"Script\" _uid=\"2\" code=\"n := 1\"/>"));
  CHECK_THAT(xml, Contains("_skipIf=\"n &gt; 2\""));
  // The .btlog's tree is valid input again, scripts included.
  CHECK(fx.factory.createTreeFromText(xml).nodes().size() == tree.nodes().size());
}
