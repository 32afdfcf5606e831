// Paper Table I as a truth table: every control node, every combination of child results
// (Success, Failure, Running) for 1 to 3 children, one tick from Idle.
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

std::string describe(const std::vector<Status>& kids) {
  std::string s;
  for (Status k : kids) s += bt_test::letter(k);
  return s;
}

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
