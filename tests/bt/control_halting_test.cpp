// Halting an ordered control node (Sequence, SequenceWithMemory, Fallback and the reactive ones) while
// one of its children runs: that child is halted exactly once, nothing else is, and the next tick
// restarts at child 0, except SequenceWithMemory, which resumes at the child that was running.
#include <catch2/catch.hpp>

#include "scripted_nodes.hpp"

using bt::Status;

namespace {

struct Ordered {
  const char* id;
  Status pass;  // what a child returns to let the node move on
};

const Ordered kOrdered[] = {{"Sequence", Status::Success},         {"SequenceWithMemory", Status::Success},
                            {"ReactiveSequence", Status::Success}, {"Fallback", Status::Failure},
                            {"ReactiveFallback", Status::Failure}};

}  // namespace

TEST_CASE("Halting an ordered node halts its running child once and only it") {
  for (const Ordered& c : kOrdered) {
    for (std::size_t n = 1; n <= 3; ++n) {
      for (std::size_t r = 0; r < n; ++r) {  // c<r> runs, the children before it passed
        INFO(c.id << " with " << n << " children, c" << r << " running");
        bt_test::Script script;
        bt::Factory factory;
        bt_test::registerScripted(factory, script);
        std::string body = std::string("<") + c.id + ">";
        for (std::size_t i = 0; i < n; ++i) {
          const std::string name = "c" + std::to_string(i);
          body += "<Act name=\"" + name + "\"/>";
          script.steady[name] = i < r ? c.pass : Status::Running;
        }
        body += std::string("</") + c.id + ">";
        bt::Tree tree = factory.createTreeFromText(bt_test::xmlTree(body));
        REQUIRE(tree.tickOnce() == Status::Running);
        REQUIRE(tree.root().children()[r]->status() == Status::Running);

        tree.haltTree();
        for (std::size_t i = 0; i < n; ++i)
          CHECK(script.count("halt:c" + std::to_string(i)) == (i == r ? 1 : 0));
        for (const bt::Node* node : tree.nodes()) CHECK(node->status() == Status::Idle);

        // Every child now passes: the tick after the halt runs the node to its end.
        for (std::size_t i = 0; i < n; ++i) script.steady["c" + std::to_string(i)] = c.pass;
        const Status end = c.pass;  // every child passed: Success for the sequences, Failure for the fallbacks
        CHECK(tree.tickOnce() == end);
        const bool resumes = std::string(c.id) == "SequenceWithMemory";
        for (std::size_t i = 0; i < n; ++i) {
          const int starts_before = i <= r ? 1 : 0;
          const int restarted = i < r && resumes ? 0 : 1;
          CHECK(script.count("start:c" + std::to_string(i)) == starts_before + restarted);
        }
        CHECK(script.count("halt:c" + std::to_string(r)) == 1);
      }
    }
  }
}
