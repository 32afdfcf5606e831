// Parallel thresholds, negative counts, and finished children not being re-ticked.
#include <catch2/catch.hpp>

#include "common/input_error.hpp"
#include "scripted_nodes.hpp"

using bt::Status;

namespace {

int resolve(int count, int n) { return count < 0 ? n + count + 1 : count; }

/// The documented rule, checked after each child in order: Success once `need_s` succeeded; Failure
/// once `need_f` failed or fewer than `need_s` can still succeed.
Status expected(const std::vector<Status>& kids, int need_s, int need_f) {
  const int n = static_cast<int>(kids.size());
  int s = 0, f = 0;
  for (Status k : kids) {
    s += k == Status::Success;
    f += k == Status::Failure;
    if (s >= need_s) return Status::Success;
    if (n - f < need_s || f >= need_f) return Status::Failure;
  }
  return Status::Running;
}

}  // namespace

TEST_CASE("Parallel success_count and failure_count over all thresholds and child results") {
  const int n = 4;
  const Status options[] = {Status::Success, Status::Failure, Status::Running};
  for (int sc : {-4, -3, -2, -1, 1, 2, 3, 4}) {
    for (int fc : {-4, -2, -1, 1, 2, 4}) {
      for (int code = 0; code < 81; ++code) {
        std::vector<Status> kids;
        for (int i = 0, c = code; i < n; ++i, c /= 3) kids.push_back(options[c % 3]);
        bt_test::Script script;
        bt::Factory factory;
        bt_test::registerScripted(factory, script);
        std::string body = "<Parallel success_count=\"" + std::to_string(sc) + "\" failure_count=\"" +
                           std::to_string(fc) + "\">";
        for (int i = 0; i < n; ++i) {
          body += "<Act name=\"k" + std::to_string(i) + "\"/>";
          script.steady["k" + std::to_string(i)] = kids[static_cast<std::size_t>(i)];
        }
        bt::Tree tree = factory.createTreeFromText(bt_test::xmlTree(body + "</Parallel>"));
        INFO("success_count=" << sc << " failure_count=" << fc << " code=" << code);
        CHECK(tree.tickOnce() == expected(kids, resolve(sc, n), resolve(fc, n)));
      }
    }
  }
}

TEST_CASE("Parallel does not re-tick finished children and halts the rest when it finishes") {
  bt_test::Script script;
  bt::Factory factory;
  bt_test::registerScripted(factory, script);
  bt::Tree tree = factory.createTreeFromText(bt_test::xmlTree(
      R"(<Parallel success_count="2"><Act name="a"/><Act name="b"/><Act name="c"/></Parallel>)"));
  script.script["a"] = {Status::Success};
  CHECK(tree.tickOnce() == Status::Running);
  script.script["c"] = {Status::Success};
  CHECK(tree.tickOnce() == Status::Success);
  CHECK(script.count("start:a") == 1);
  CHECK(script.count("run:a") == 0);   // finished: not ticked again
  CHECK(script.count("halt:b") == 1);  // still running when the threshold was met
  CHECK(script.count("halt:c") == 0);
}

TEST_CASE("Parallel thresholds that can never be met are an error at creation") {
  bt::Factory factory;
  const std::string xml = bt_test::xmlTree(
      "\n<Parallel success_count=\"3\">\n<AlwaysSuccess/><AlwaysSuccess/></Parallel>");
  try {
    factory.createTreeFromText(xml, "p.xml");
    FAIL("expected an InputError");
  } catch (const common::InputError& e) {
    CHECK(e.where().file == "p.xml");
    CHECK(e.where().line == 2);
    CHECK_THAT(e.what(), Catch::Contains("success_count"));
  }
  CHECK_THROWS_AS(factory.createTreeFromText(bt_test::xmlTree(
                      R"(<Parallel failure_count="-4"><AlwaysSuccess/><AlwaysSuccess/></Parallel>)")),
                  common::InputError);
}
