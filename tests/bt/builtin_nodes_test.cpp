// The built-in nodes added for BehaviorTree.CPP 4.10: truth tables over child results, and halting checked
// on the instrumented Act/Cond leaves of scripted_nodes.hpp.
#include <catch2/catch.hpp>

#include "common/input_error.hpp"
#include "scripted_nodes.hpp"

using bt::Status;
using Catch::Matchers::Contains;

namespace {

const Status S = Status::Success, F = Status::Failure, R = Status::Running;

using bt_test::Fixture;

std::string acts(const std::vector<Status>& kids, Fixture& fx, const char* prefix = "c") {
  std::string body;
  for (std::size_t i = 0; i < kids.size(); ++i) {
    const std::string name = prefix + std::to_string(i);
    fx.script.steady[name] = kids[i];
    body += "<Act name=\"" + name + "\"/>";
  }
  return body;
}

std::vector<std::vector<Status>> combos(std::size_t n, std::vector<Status> values) {
  std::vector<std::vector<Status>> out{{}};
  for (std::size_t k = 0; k < n; ++k) {
    std::vector<std::vector<Status>> next;
    for (const auto& prefix : out)
      for (Status s : values) {
        auto v = prefix;
        v.push_back(s);
        next.push_back(v);
      }
    out = next;
  }
  return out;
}

using bt_test::describe;

}  // namespace

TEST_CASE("AsyncSequence and AsyncFallback: one finished child per tick, same verdict as the plain node") {
  for (std::size_t n = 1; n <= 3; ++n)
    for (const auto& kids : combos(n, {S, F})) {
      for (const bool sequence : {true, false}) {
        Fixture fx;
        const std::string node = sequence ? "AsyncSequence" : "AsyncFallback";
        bt::Tree tree = fx.make("<" + node + ">" + acts(kids, fx) + "</" + node + ">");
        INFO(node << " " << describe(kids));
        const Status pass = sequence ? S : F;
        std::size_t decisive = kids.size();  // ticks: one per child up to the first that stops the node
        for (std::size_t i = 0; i < kids.size(); ++i)
          if (kids[i] != pass) {
            decisive = i + 1;
            break;
          }
        Status last = R;
        std::size_t ticks = 0;
        while (last == R && ticks < 10) last = tree.tickOnce(), ++ticks;
        CHECK(ticks == decisive);
        CHECK(last == (decisive == kids.size() && kids.back() == pass ? pass : (sequence ? F : S)));
      }
    }
}

TEST_CASE("ParallelAll waits for every child; Failure once max_failures failed") {
  for (std::size_t n = 1; n <= 3; ++n)
    for (const auto& kids : combos(n, {S, F, R}))
      for (const int max_failures : {1, 2}) {
        if (static_cast<std::size_t>(max_failures) > n) continue;
        Fixture fx;
        bt::Tree tree = fx.make("<ParallelAll max_failures=\"" + std::to_string(max_failures) + "\">" + acts(kids, fx) +
                                "</ParallelAll>");
        INFO(describe(kids) << " max_failures=" << max_failures);
        int failures = 0;
        bool running = false;
        for (Status k : kids) failures += k == F, running |= k == R;
        const Status expected = running ? R : failures >= max_failures ? F : S;
        CHECK(tree.tickOnce() == expected);
        if (running) {
          // Finished children are not ticked again; running ones are.
          tree.tickOnce();
          for (std::size_t i = 0; i < n; ++i)
            CHECK(tree.root().children()[i]->counts().ticks == (kids[i] == R ? 2u : 1u));
        }
      }
  Fixture fx;
  CHECK_THROWS_WITH(fx.make("<ParallelAll max_failures=\"3\"><Act/><Act/></ParallelAll>"), Contains("could never fail"));
}

TEST_CASE("IfThenElse: the condition picks a branch once; WhileDoElse re-checks it every tick") {
  for (const Status cond : {S, F})
    for (const Status then_ : {S, F, R})
      for (const Status else_ : {S, F, R})
        for (const bool has_else : {true, false}) {
          Fixture fx;
          fx.script.steady = {{"cond", cond}, {"then", then_}, {"else", else_}};
          const std::string kids =
              "<Act name=\"cond\"/><Act name=\"then\"/>" + std::string(has_else ? "<Act name=\"else\"/>" : "");
          const Status expected = cond == S ? then_ : has_else ? else_ : F;
          for (const char* node : {"IfThenElse", "WhileDoElse"}) {
            INFO(node << " cond " << bt_test::letter(cond) << " then " << bt_test::letter(then_) << " else "
                      << bt_test::letter(else_) << (has_else ? "" : " (no else)"));
            bt::Tree tree = fx.make(std::string("<") + node + ">" + kids + "</" + node + ">");
            CHECK(tree.tickOnce() == expected);
            if (expected == R) {
              tree.tickOnce();
              const bool recheck = std::string(node) == "WhileDoElse";
              CHECK(tree.root().children()[0]->counts().ticks == (recheck ? 2u : 1u));
            }
          }
        }
  Fixture fx;
  CHECK_THROWS_WITH(fx.make("<IfThenElse><Act/></IfThenElse>"), Contains("needs 2 or 3 children"));
}

TEST_CASE("WhileDoElse halts the running branch when the condition changes") {
  Fixture fx;
  fx.script.script["cond"] = {S, F};
  bt::Tree tree = fx.make("<WhileDoElse><Cond name=\"cond\"/><Act name=\"then\"/><Act name=\"else\"/></WhileDoElse>");
  CHECK(tree.tickOnce() == R);
  CHECK(tree.tickOnce() == R);
  const int halted = fx.script.indexOf("halt:then");
  REQUIRE(halted >= 0);
  CHECK(halted < fx.script.indexOf("start:else"));  // stopped before the other branch starts
  CHECK(fx.script.count("halt:then") == 1);
}

TEST_CASE("Switch ticks the matching case (numbers, enum names, text) and halts a branch it leaves") {
  Fixture fx;
  fx.factory.registerScriptingEnum("RED", 2);
  bt::Tree tree = fx.make(R"(<Sequence><Script code="v := 1"/>
    <Switch3 variable="{v}" case_1="1" case_2="RED" case_3="3.5"><Act name="a"/><Act name="b"/><Act name="c"/><Act name="d"/></Switch3>
  </Sequence>)");
  const auto ran = [&](const char* name) { return fx.script.count(std::string("start:") + name); };
  tree.tickOnce();
  CHECK(ran("a") == 1);
  tree.blackboard().set("v", 2);  // RED: a is halted, b starts
  tree.tickOnce();
  CHECK(fx.script.count("halt:a") == 1);
  CHECK(ran("b") == 1);
  tree.blackboard().set("v", 7);  // no case: the default child
  tree.tickOnce();
  CHECK(ran("d") == 1);
  CHECK(ran("c") == 0);

  Fixture text;
  bt::Tree t2 = text.make(R"(<Switch2 variable="{mode}" case_1="fast" case_2="slow"><Act name="f"/><Act name="s"/><Act name="other"/></Switch2>)");
  t2.blackboard().set("mode", std::string("slow"));
  t2.tickOnce();
  CHECK(text.script.count("start:s") == 1);
  CHECK_THROWS_WITH(fx.make("<Switch2 variable=\"1\" case_1=\"1\" case_2=\"2\"><Act/><Act/></Switch2>"),
                    Contains("needs 3 children"));
}

TEST_CASE("TryCatch: a failing try block runs the catch child, then fails") {
  struct Row {
    std::vector<Status> tries;
    Status catch_;
    Status first, second;  // the results of two ticks
    bool catch_ran;
  };
  const Row rows[] = {
      {{S, S}, S, S, S, false}, {{S, F}, S, F, F, true}, {{F, S}, F, F, F, true},
      {{R, S}, S, R, R, false}, {{F}, R, R, R, true},
  };
  for (const Row& row : rows) {
    Fixture fx;
    fx.script.steady["catch"] = row.catch_;
    bt::Tree tree = fx.make("<TryCatch>" + acts(row.tries, fx) + "<Act name=\"catch\"/></TryCatch>");
    INFO(describe(row.tries) << " catch " << bt_test::letter(row.catch_));
    CHECK(tree.tickOnce() == row.first);
    CHECK(tree.tickOnce() == row.second);
    CHECK((fx.script.count("start:catch") > 0) == row.catch_ran);
  }
  for (const bool on_halt : {false, true}) {
    Fixture fx;
    fx.script.steady["catch"] = S;
    bt::Tree tree = fx.make(std::string("<TryCatch catch_on_halt=\"") + (on_halt ? "true" : "false") +
                            "\"><Act name=\"try\"/><Act name=\"catch\"/></TryCatch>");
    CHECK(tree.tickOnce() == R);
    tree.haltTree();
    CHECK(fx.script.count("halt:try") == 1);
    CHECK(fx.script.count("start:catch") == (on_halt ? 1 : 0));
  }
}

TEST_CASE("KeepRunningUntilFailure, RunOnce and Delay truth tables") {
  for (const auto& [child, expected] : {std::pair{S, R}, std::pair{F, F}, std::pair{R, R}}) {
    Fixture fx;
    fx.script.steady["x"] = child;
    CHECK(fx.make("<KeepRunningUntilFailure><Act name=\"x\"/></KeepRunningUntilFailure>").tickOnce() == expected);
  }
  for (const Status child : {S, F}) {
    for (const bool skip : {true, false}) {
      Fixture fx;
      fx.script.steady["x"] = child;
      bt::Tree tree = fx.make(std::string("<Sequence><RunOnce then_skip=\"") + (skip ? "true" : "false") +
                              "\"><Act name=\"x\"/></RunOnce><Act name=\"after\"/></Sequence>");
      fx.script.steady["after"] = S;
      tree.tickOnce();
      const Status second = tree.tickOnce();
      CHECK(fx.script.count("start:x") == 1);  // never re-run
      // Skipped: the Sequence moves past it; else the first result again.
      CHECK(second == (skip || child == S ? S : F));
    }
  }
  Fixture fx;
  fx.script.steady["x"] = S;
  bt::Tree tree = fx.make("<Delay delay_msec=\"30\"><Act name=\"x\"/></Delay>");
  std::vector<Status> got;
  for (int k = 0; k < 4; ++k, tree.manualClock().advance(0.01)) got.push_back(tree.tickOnce());
  CHECK(got == std::vector<Status>{R, R, R, S});  // t = 0, 10, 20 ms wait; t = 30 ms ticks the child
  CHECK(fx.script.count("start:x") == 1);
}

TEST_CASE("Sleep runs for msec of tree time") {
  Fixture fx;
  bt::Tree tree = fx.make("<Sleep msec=\"30\"/>");
  std::vector<Status> got;
  for (int k = 0; k < 5; ++k, tree.manualClock().advance(0.01)) got.push_back(tree.tickOnce());
  CHECK(got == std::vector<Status>{R, R, R, S, R});  // and starts over once finished
  CHECK(fx.make("<Sleep msec=\"0\"/>").tickOnce() == S);
  CHECK_THROWS_WITH(fx.make("<Sleep msec=\"-1\"/>"), Contains("msec must be >= 0"));
}

TEST_CASE("Loop nodes run the child once per element, one element per tick") {
  Fixture fx;
  bt::Tree tree = fx.make(R"(<Sequence>
    <Script code="sum := 0.0; text := ''; n := 0"/>
    <LoopInt queue="1;2;3" value="{i}"><Script code="sum += i"/></LoopInt>
    <LoopDouble queue="0.5;0.25" value="{d}"><Script code="sum += d"/></LoopDouble>
    <LoopString queue="a;b" value="{s}"><Script code="text := text .. s"/></LoopString>
    <LoopBool queue="true;false;true" value="{b}"><Script code="n += b ? 1 : 0"/></LoopBool>
  </Sequence>)");
  int ticks = 1;
  while (tree.tickOnce() == R) ++ticks;
  CHECK(tree.lastStatus() == S);
  CHECK(ticks == 3 + 2 + 2 + 3 + 1);  // one per element, and the tick that finds the queues empty
  CHECK(tree.blackboard().get<double>("sum") == 6.75);
  CHECK(tree.blackboard().get<std::string>("text") == "ab");
  CHECK(tree.blackboard().get<int>("n") == 2);
  CHECK(fx.make(R"(<LoopInt queue="" if_empty="FAILURE" value="{i}"><AlwaysSuccess/></LoopInt>)").tickOnce() == F);
  fx.script.steady["x"] = F;
  CHECK(fx.make(R"(<LoopInt queue="1;2" value="{i}"><Act name="x"/></LoopInt>)").tickOnce() == F);
  CHECK_THROWS_WITH(fx.make(R"(<LoopInt queue="1;x" value="{i}"><Act/></LoopInt>)"), Contains("is not a vector<int>"));
}

TEST_CASE("Precondition gates the start of its child") {
  Fixture fx;
  bt::Tree tree = fx.make(R"(<Sequence><Script code="go := false"/>
      <Precondition if="go" else="SKIPPED"><Act name="x"/></Precondition><Act name="after"/></Sequence>)");
  fx.script.steady["after"] = S;
  CHECK(tree.tickOnce() == S);  // skipped: the Sequence went on
  CHECK(fx.script.count("start:x") == 0);
  bt::Tree t2 = fx.make(R"(<Sequence><Script code="go := true"/>
      <Precondition if="go"><Act name="y"/></Precondition></Sequence>)");
  CHECK(t2.tickOnce() == R);
  t2.blackboard().set("go", false);  // not re-checked while the child runs
  CHECK(t2.tickOnce() == R);
  CHECK(fx.script.count("run:y") == 1);
  CHECK(fx.make(R"(<Precondition if="1 > 2"><Act name="z"/></Precondition>)").tickOnce() == F);  // else: FAILURE
}

TEST_CASE("SkipUnlessUpdated, WaitValueUpdate and WasEntryUpdated see writes of an entry") {
  Fixture fx;
  fx.script.steady["x"] = S;
  bt::Tree tree = fx.make(R"(<Sequence><Script code="v := 1"/>
      <SkipUnlessUpdated entry="v"><Act name="x"/></SkipUnlessUpdated>
      <WasEntryUpdated entry="{v}"/></Sequence>)");
  CHECK(tree.tickOnce() == S);  // first look: written once, so updated
  CHECK(fx.script.count("start:x") == 1);
  bt::Tree t2 = fx.make(R"(<Sequence><SkipUnlessUpdated entry="{w}"><Act name="x"/></SkipUnlessUpdated>
      <WasEntryUpdated entry="w"/></Sequence>)");
  t2.blackboard().set("w", 1);
  CHECK(t2.tickOnce() == S);
  CHECK(t2.tickOnce() == F);  // no write since: skipped, then WasEntryUpdated fails
  CHECK(fx.script.count("start:x") == 2);
  t2.blackboard().set("w", 2);
  CHECK(t2.tickOnce() == S);

  bt::Tree t3 = fx.make(R"(<WaitValueUpdate entry="u"><Act name="x"/></WaitValueUpdate>)");
  CHECK(t3.tickOnce() == R);
  CHECK(t3.tickOnce() == R);
  t3.blackboard().set("u", 0.5);
  CHECK(t3.tickOnce() == S);
}

TEST_CASE("SetBlackboard writes typed entries; UnsetBlackboard makes them unwritten") {
  Fixture fx;
  fx.factory.registerSimpleCondition("Check", [](bt::Node& n) { return n.getInput<int>("n") == 42 ? S : F; },
                                     {bt::InputPort<int>("n")});
  bt::Tree tree = fx.make(R"(<Sequence>
      <SetBlackboard value="42" output_key="answer"/><Check n="{answer}"/>
      <SetBlackboard value="{answer}" output_key="{copy}"/><SetBlackboard value="text" output_key="label"/>
      <UnsetBlackboard key="label"/></Sequence>)");
  CHECK(tree.tickOnce() == S);
  CHECK(tree.blackboard().get<int>("answer") == 42);  // typed by the port that reads it
  CHECK(tree.blackboard().get<int>("copy") == 42);
  CHECK_FALSE(tree.blackboard().find("label")->written());
  try {
    fx.make("<Sequence>\n<SetBlackboard value=\"abc\" output_key=\"{n}\"/>\n<Check n=\"{n}\"/></Sequence>");
    FAIL("no error");
  } catch (const common::InputError& e) {
    CHECK(e.where().line == 2);
    CHECK_THAT(e.what(), Contains("'abc' is not a int"));
  }
}

TEST_CASE("A node whose children were all skipped is skipped; the root then reports Skipped") {
  for (const char* node : {"Sequence", "Fallback", "ReactiveSequence", "ReactiveFallback", "Parallel", "ParallelAll",
                           "SequenceWithMemory", "AsyncSequence"}) {
    Fixture fx;
    bt::Tree tree = fx.make(std::string("<") + node + "><Act name=\"a\" _skipIf=\"true\"/><Act name=\"b\" _skipIf=\"1\"/></" +
                            node + ">");
    INFO(node);
    CHECK(tree.tickOnce() == Status::Skipped);
    CHECK(tree.root().status() == Status::Idle);
    CHECK(fx.script.events.empty());
  }
  for (const char* decorator : {"Inverter", "ForceSuccess", "ForceFailure", "KeepRunningUntilFailure"}) {
    Fixture fx;
    INFO(decorator);
    CHECK(fx.make(std::string("<") + decorator + "><Act _skipIf=\"true\"/></" + decorator + ">").tickOnce() ==
          Status::Skipped);
  }
}

TEST_CASE("SequenceStar is SequenceWithMemory, with a one-line deprecation warning") {
  Fixture fx;
  std::vector<std::string> warnings;
  fx.factory.setWarningSink([&](const std::string& w) { warnings.push_back(w); });
  fx.script.script["b"] = {F, S};
  fx.script.steady["a"] = S;
  bt::Tree tree = fx.factory.createTreeFromText(
      "<root BTCPP_format=\"4\">\n<BehaviorTree>\n<SequenceStar><Act name=\"a\"/><Act name=\"b\"/></SequenceStar>\n"
      "</BehaviorTree></root>", "star.xml");
  REQUIRE(warnings.size() == 1);
  CHECK(warnings[0] == "star.xml:3: warning: 'SequenceStar' is deprecated, use 'SequenceWithMemory'");
  CHECK(tree.tickOnce() == F);
  CHECK(tree.tickOnce() == S);
  CHECK(fx.script.count("start:a") == 1);  // memory: a is not redone after b failed
}

TEST_CASE("Data errors found by a tick are InputErrors at the node's line") {
  Fixture fx;
  const struct {
    std::string body;
    const char* message;
  } cases[] = {
      {"<Sequence>\n<Switch2 variable=\"{nokey}\" case_1=\"1\" case_2=\"2\"><Act/><Act/><Act/></Switch2></Sequence>",
       "no blackboard entry 'nokey'"},
      {"<Sequence>\n<SetBlackboard value=\"{nokey}\" output_key=\"out\"/></Sequence>", "no blackboard entry 'nokey' to copy"},
      {"<Sequence>\n<LoopInt queue=\"{q}\" value=\"{v}\"><Act/></LoopInt></Sequence>", "reads blackboard entry 'q' before"},
  };
  for (const auto& c : cases) {
    INFO(c.body);
    bt::Tree tree = fx.make(c.body);
    try {
      tree.tickOnce();
      FAIL("no error");
    } catch (const common::InputError& e) {
      CHECK(e.where().file == "t.xml");
      CHECK(e.where().line == 2);
      CHECK_THAT(e.what(), Contains(c.message));
    }
  }
}
