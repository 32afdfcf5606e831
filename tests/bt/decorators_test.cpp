// Every decorator: Inverter, ForceSuccess, ForceFailure, RetryUntilSuccessful, Repeat, Timeout.
#include <catch2/catch.hpp>

#include "scripted_nodes.hpp"

using bt::Status;

namespace {

using bt_test::Fixture;

Status decorate(const std::string& decorator, Status child) {
  Fixture fx;
  fx.script.steady["x"] = child;
  bt::Tree tree = fx.make("<" + decorator + "><Act name=\"x\"/></" + decorator + ">");
  return tree.tickOnce();
}

}  // namespace

TEST_CASE("Inverter ForceSuccess and ForceFailure truth tables") {
  const Status S = Status::Success, F = Status::Failure, R = Status::Running;
  struct Row {
    Status child, inverter, force_success, force_failure;
  };
  for (const Row& row : {Row{S, F, S, F}, Row{F, S, S, F}, Row{R, R, R, R}}) {
    INFO("child " << bt_test::letter(row.child));
    CHECK(decorate("Inverter", row.child) == row.inverter);
    CHECK(decorate("ForceSuccess", row.child) == row.force_success);
    CHECK(decorate("ForceFailure", row.child) == row.force_failure);
  }
}

TEST_CASE("RetryUntilSuccessful retries within the tick up to num_attempts") {
  for (int attempts : {1, 2, 3, 5}) {
    for (int failures_first = 0; failures_first <= 6; ++failures_first) {
      Fixture fx;
      for (int i = 0; i < failures_first; ++i) fx.script.script["x"].push_back(Status::Failure);
      fx.script.steady["x"] = Status::Success;
      bt::Tree tree = fx.make("<RetryUntilSuccessful num_attempts=\"" + std::to_string(attempts) +
                              "\"><Act name=\"x\"/></RetryUntilSuccessful>");
      INFO("attempts " << attempts << " failures first " << failures_first);
      const Status s = tree.tickOnce();
      CHECK(s == (failures_first < attempts ? Status::Success : Status::Failure));
      CHECK(fx.script.count("start:x") == std::min(failures_first + 1, attempts));
    }
  }
}

TEST_CASE("RetryUntilSuccessful hands back control while the child runs and counts across ticks") {
  Fixture fx;
  fx.script.script["x"] = {Status::Running, Status::Failure, Status::Running, Status::Failure};
  bt::Tree tree = fx.make(R"(<RetryUntilSuccessful num_attempts="2"><Act name="x"/></RetryUntilSuccessful>)");
  CHECK(tree.tickOnce() == Status::Running);
  CHECK(tree.tickOnce() == Status::Running);  // first failure, second attempt started and running
  CHECK(tree.tickOnce() == Status::Failure);  // second failure: out of attempts
  CHECK(fx.script.count("start:x") == 2);
}

TEST_CASE("Repeat runs a succeeding child num_cycles times and stops on failure") {
  for (int cycles : {0, 1, 3, 4}) {
    Fixture fx;
    fx.script.steady["x"] = Status::Success;
    bt::Tree tree = fx.make("<Repeat num_cycles=\"" + std::to_string(cycles) + "\"><Act name=\"x\"/></Repeat>");
    CHECK(tree.tickOnce() == Status::Success);
    CHECK(fx.script.count("start:x") == cycles);
  }
  Fixture fx;
  fx.script.script["x"] = {Status::Success, Status::Failure};
  bt::Tree tree = fx.make(R"(<Repeat num_cycles="5"><Act name="x"/></Repeat>)");
  CHECK(tree.tickOnce() == Status::Failure);
  CHECK(fx.script.count("start:x") == 2);
  fx.script.steady["x"] = Status::Success;
  CHECK(tree.tickOnce() == Status::Success);  // the cycle count restarted after the failure
  CHECK(fx.script.count("start:x") == 7);
}

TEST_CASE("Timeout fails and halts its child after msec of tree time, never wall time") {
  Fixture fx;
  bt::Tree tree = fx.make(R"(<Timeout msec="100"><Act name="x"/></Timeout>)");
  double t = 5.0;
  tree.setClock([&t] { return t; });
  for (double at : {5.0, 5.05, 5.099}) {
    t = at;
    CHECK(tree.tickOnce() == Status::Running);
  }
  t = 5.1;
  CHECK(tree.tickOnce() == Status::Failure);
  CHECK(fx.script.count("halt:x") == 1);
  CHECK(fx.script.count("run:x") == 2);  // not ticked after its deadline
  // The timer restarts with the child.
  t = 7.0;
  CHECK(tree.tickOnce() == Status::Running);
  t = 7.099;
  CHECK(tree.tickOnce() == Status::Running);
  CHECK(fx.script.count("start:x") == 2);
}

TEST_CASE("Timeout passes a result that comes in time and resets its timer") {
  Fixture fx;
  bt::Tree tree = fx.make(R"(<Timeout msec="10"><Act name="x"/></Timeout>)");
  double t = 0.0;
  tree.setClock([&t] { return t; });
  fx.script.script["x"] = {Status::Running, Status::Success};
  CHECK(tree.tickOnce() == Status::Running);
  t = 0.009;
  CHECK(tree.tickOnce() == Status::Success);
  t = 1.0;  // long after the first start: a fresh run has the full 10 ms
  CHECK(tree.tickOnce() == Status::Running);
}

TEST_CASE("tickWhileRunning ticks at the period of the injected clock") {
  Fixture fx;
  bt::Tree tree = fx.make(R"(<Timeout msec="50"><Act name="x"/></Timeout>)");
  double sim_s = 0.0;
  int steps = 0;
  tree.setClock([&sim_s] { return sim_s; });
  const Status s = tree.tickWhileRunning(0.01, [&](double until_s) {
    while (sim_s < until_s - 1e-12) {
      sim_s += 0.001;  // a 1 ms physics step
      ++steps;
    }
  });
  CHECK(s == Status::Failure);
  CHECK(tree.tickCount() == 6);  // ticks at 0, 10, ..., 50 ms; the last one times out
  CHECK(steps == 50);
  CHECK(fx.script.count("halt:x") == 1);
}

TEST_CASE("tickWhileRunning stops at max_duration and halts the tree") {
  Fixture fx;
  bt::Tree tree = fx.make(R"(<Act name="x"/>)");
  CHECK(tree.tickWhileRunning(0.1, {}, 1.0) == Status::Running);
  CHECK(tree.tickCount() == 11);
  CHECK(fx.script.count("halt:x") == 1);
  CHECK(tree.manualClock().now() == Approx(1.0));
}
