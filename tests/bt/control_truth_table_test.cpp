// Paper Table I as a truth table: every control node, every combination of child results
// (Success, Failure, Running) for 1 to 3 children, one tick from Idle; and for the ordered nodes the
// tick after a child ran: where it resumes (memory) or restarts (reactive), for each outcome of that child.
#include <catch2/catch.hpp>

#include "scripted_nodes.hpp"

using bt::Status;

namespace {

const Status kResults[] = {Status::Success, Status::Failure, Status::Running};

/// Table I, read left to right: the first child that does not return `pass` decides.
Status expectedOrdered(const std::vector<Status>& kids, Status pass, std::size_t& ticked) {
  ticked = 0;
  for (Status s : kids) {
    ++ticked;
    if (s != pass) return s;
  }
  return pass;
}

/// Table I for Parallel: Success if all succeed, Failure if one fails, else Running.
Status expectedParallel(const std::vector<Status>& kids) {
  bool all_success = true;
  for (Status s : kids) {
    if (s == Status::Failure) return Status::Failure;
    all_success &= s == Status::Success;
  }
  return all_success ? Status::Success : Status::Running;
}

std::vector<std::vector<Status>> allCombinations(std::size_t n) {
  std::vector<std::vector<Status>> out{{}};
  for (std::size_t k = 0; k < n; ++k) {
    std::vector<std::vector<Status>> next;
    for (const auto& prefix : out)
      for (Status s : kResults) {
        auto v = prefix;
        v.push_back(s);
        next.push_back(v);
      }
    out = next;
  }
  return out;
}

struct Outcome {
  Status result;
  std::vector<std::uint64_t> child_ticks;
};

Outcome tickOnceWith(const std::string& control, const std::vector<Status>& kids) {
  bt_test::Script script;
  bt::Factory factory;
  bt_test::registerScripted(factory, script);
  std::string body = "<" + control + ">";
  for (std::size_t i = 0; i < kids.size(); ++i) {
    const std::string name = "c" + std::to_string(i);
    body += "<Act name=\"" + name + "\"/>";
    script.steady[name] = kids[i];
  }
  body += "</" + control + ">";
  bt::Tree tree = factory.createTreeFromText(bt_test::xmlTree(body));
  Outcome out{tree.tickOnce(), {}};
  for (const bt::Node* child : tree.root().children()) out.child_ticks.push_back(child->counts().ticks);
  return out;
}

using bt_test::describe;

}  // namespace

TEST_CASE("Table I truth table for the sequences: first non-success child decides") {
  for (const char* control : {"Sequence", "ReactiveSequence", "SequenceWithMemory"}) {
    for (std::size_t n = 1; n <= 3; ++n) {
      for (const auto& kids : allCombinations(n)) {
        INFO(control << " children " << describe(kids));
        std::size_t ticked = 0;
        const Status expected = expectedOrdered(kids, Status::Success, ticked);
        const Outcome got = tickOnceWith(control, kids);
        CHECK(got.result == expected);
        for (std::size_t i = 0; i < n; ++i) CHECK(got.child_ticks[i] == (i < ticked ? 1u : 0u));
      }
    }
  }
}

TEST_CASE("Table I truth table for the fallbacks: first non-failure child decides") {
  for (const char* control : {"Fallback", "ReactiveFallback"}) {
    for (std::size_t n = 1; n <= 3; ++n) {
      for (const auto& kids : allCombinations(n)) {
        INFO(control << " children " << describe(kids));
        std::size_t ticked = 0;
        const Status expected = expectedOrdered(kids, Status::Failure, ticked);
        const Outcome got = tickOnceWith(control, kids);
        CHECK(got.result == expected);
        for (std::size_t i = 0; i < n; ++i) CHECK(got.child_ticks[i] == (i < ticked ? 1u : 0u));
      }
    }
  }
}

TEST_CASE("Table I truth table for Parallel with default thresholds") {
  for (std::size_t n = 1; n <= 3; ++n) {
    for (const auto& kids : allCombinations(n)) {
      INFO("Parallel children " << describe(kids));
      CHECK(tickOnceWith("Parallel", kids).result == expectedParallel(kids));
    }
  }
}

TEST_CASE("A finished root is reset so the next tick starts the tree over") {
  bt_test::Script script;
  bt::Factory factory;
  bt_test::registerScripted(factory, script);
  script.steady["a"] = Status::Success;
  bt::Tree tree = factory.createTreeFromText(bt_test::xmlTree(R"(<Sequence><Act name="a"/></Sequence>)"));
  CHECK(tree.tickOnce() == Status::Success);
  CHECK(tree.root().status() == Status::Idle);
  CHECK(tree.tickOnce() == Status::Success);
  CHECK(script.count("start:a") == 2);
  CHECK(tree.lastStatus() == Status::Success);
}

namespace {

/// A tree of `kids.size()` scripted actions under `control`: c<i> returns kids[i] on the first tick,
/// and, for the child that ran, `then` on the second; the others keep their first result.
struct TwoTicks {
  Status first;
  Status second;
  std::vector<std::uint64_t> child_ticks;  // after both ticks
};

TwoTicks tickTwiceWith(const std::string& control, const std::vector<Status>& kids, Status then) {
  bt_test::Script script;
  bt::Factory factory;
  bt_test::registerScripted(factory, script);
  std::string body = "<" + control + ">";
  for (std::size_t i = 0; i < kids.size(); ++i) {
    const std::string name = "c" + std::to_string(i);
    body += "<Act name=\"" + name + "\"/>";
    script.steady[name] = kids[i];
    if (kids[i] == Status::Running) script.script[name] = {Status::Running, then};
  }
  body += "</" + control + ">";
  bt::Tree tree = factory.createTreeFromText(bt_test::xmlTree(body));
  TwoTicks out{tree.tickOnce(), tree.tickOnce(), {}};
  for (const bt::Node* child : tree.root().children()) out.child_ticks.push_back(child->counts().ticks);
  return out;
}

}  // namespace

TEST_CASE("Truth table of the tick after a child ran: memory nodes resume it, reactive ones re-tick from child 0") {
  struct Control {
    const char* id;
    Status pass;
    bool reactive;
  };
  for (const Control c : {Control{"Sequence", Status::Success, false}, Control{"SequenceWithMemory", Status::Success, false},
                          Control{"ReactiveSequence", Status::Success, true}, Control{"Fallback", Status::Failure, false},
                          Control{"ReactiveFallback", Status::Failure, true}}) {
    for (std::size_t n = 1; n <= 3; ++n) {
      for (const auto& kids : allCombinations(n)) {
        std::size_t ticked = 0;
        if (expectedOrdered(kids, c.pass, ticked) != Status::Running) continue;
        const std::size_t r = ticked - 1;  // the child that ran
        for (Status then : kResults) {
          INFO(c.id << " children " << describe(kids) << ", c" << r << " then " << bt_test::letter(then));
          const TwoTicks got = tickTwiceWith(c.id, kids, then);
          CHECK(got.first == Status::Running);
          // After the running child, the rest of the table applies to its new result and the later children.
          std::vector<Status> rest{then};
          rest.insert(rest.end(), kids.begin() + static_cast<std::ptrdiff_t>(r) + 1, kids.end());
          std::size_t ticked_rest = 0;
          CHECK(got.second == expectedOrdered(rest, c.pass, ticked_rest));
          for (std::size_t i = 0; i < n; ++i) {
            std::uint64_t expected_ticks = 0;
            if (i < r) expected_ticks = c.reactive ? 2 : 1;
            else if (i == r) expected_ticks = 2;
            else expected_ticks = i - r < ticked_rest ? 1 : 0;
            CHECK(got.child_ticks[i] == expected_ticks);
          }
        }
      }
    }
  }
}
