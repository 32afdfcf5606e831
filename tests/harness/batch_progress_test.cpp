// Progress line: durations, ETA from the trials measured in this invocation, throttling, silence.
#include <catch2/catch.hpp>

#include <sstream>

#include "harness/batch/progress.hpp"

using namespace harness::batch;
using Catch::Matchers::Contains;

TEST_CASE("durations are printed as seconds minutes or hours") {
  CHECK(formatDuration(0) == "0s");
  CHECK(formatDuration(42.4) == "42s");
  CHECK(formatDuration(187) == "3m07s");
  CHECK(formatDuration(2 * 3600 + 5 * 60 + 59) == "2h05m");
  CHECK(formatDuration(-5) == "0s");
}

TEST_CASE("the ETA extrapolates the rate of this invocation only") {
  ProgressCounts c;
  c.trials_total = 1000;
  CHECK(etaSeconds(c) < 0);  // nothing measured
  c.trials_done = 100;
  c.elapsed_s = 10;
  CHECK(etaSeconds(c) == Approx(90.0));
  // 400 trials kept by --resume: 100 measured in 10 s, 500 left.
  c.trials_done = 500;
  c.trials_resumed = 400;
  CHECK(etaSeconds(c) == Approx(50.0));
  c.trials_done = 1000;
  CHECK(etaSeconds(c) == 0.0);
}

TEST_CASE("the progress line names runs trials errors and ETA") {
  ProgressCounts c{3, 20, 150, 2000, 0, 2, 65};
  const std::string line = formatProgress(c);
  CHECK_THAT(line, Contains("runs 3/20"));
  CHECK_THAT(line, Contains("trials 150/2000 (7.5%)"));
  CHECK_THAT(line, Contains("errors 2"));
  CHECK_THAT(line, Contains("elapsed 1m05s"));
  CHECK_THAT(line, Contains("ETA 13m22s"));  // 65 s / 150 trials x 1850 left = 801.7 s
}

TEST_CASE("a disabled reporter writes nothing and still counts") {
  std::ostringstream out;
  ProgressReporter p(out, false, 2, 10, [] { return 0.0; });
  p.resumed(1, 5);
  p.trialDone(true);
  p.runDone(false);
  p.finish();
  CHECK(out.str().empty());
  const auto c = p.counts();
  CHECK(c.runs_done == 2);
  CHECK(c.trials_done == 6);
  CHECK(c.trials_resumed == 5);
  CHECK(c.errors == 1);
}

TEST_CASE("an enabled reporter redraws in place at most at its rate") {
  std::ostringstream out;
  double now = 0;
  ProgressReporter p(out, true, 1, 100, [&] { return now; }, 1.0);
  for (int i = 0; i < 50; ++i) {
    now += 0.1;  // 5 s in all: about five redraws, not fifty
    p.trialDone(false);
  }
  p.finish();
  const std::string s = out.str();
  const auto redraws = std::count(s.begin(), s.end(), '\r');
  CHECK(redraws >= 5);
  CHECK(redraws <= 7);
  CHECK(s.back() == '\n');
  CHECK_THAT(s, Contains("trials 50/100"));
}
