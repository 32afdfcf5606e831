// `harness run --record` and `harness view` end to end on a short peg-ring run: recording changes no
// result, the selections pick the trials they name, the recording holds the trial at 100 Hz, its .btlog
// matches its tick trace, and bad input is one line with exit code 2.
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <filesystem>

#include "bt/btlog.hpp"
#include "support/run_command.hpp"
#include "support/temp_dir.hpp"
#include "tasks/peg_ring/record_json.hpp"
#include "tasks/recording/trial_recording.hpp"
#include "support/paths.hpp"

namespace {

namespace fs = std::filesystem;
using test_support::runHarness;

// 2 seeds x 3 insertions, the default experiment otherwise.
test_support::CommandResult shortRun(const std::string& out, const std::string& record) {
  return runHarness("run '" + test_support::sourceDir() + "/experiments/peg_ring.json' --out '" + out +
                    "' --seeds 1..2 --jobs 2 --quiet --set trials.insertions=3 --set 'table.checkpoints=[0,2]' "
                    "--set table.window=1" + (record.empty() ? "" : " --record " + record));
}

std::vector<std::string> recordings(const std::string& out) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(fs::path(out) / "runs"))
    if (e.path().extension() == ".rec" || e.path().extension() == ".btlog") names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace

TEST_CASE("recording every trial changes no result and records each trial whole at 100 Hz") {
  test_support::TempDir dir;
  const std::string plain = dir.file("plain"), recorded = dir.file("recorded");
  REQUIRE(shortRun(plain, "").exit_code == 0);
  const auto r = shortRun(recorded, "all");
  REQUIRE(r.exit_code == 0);
  CHECK(test_support::readAll(plain + "/summary.json") == test_support::readAll(recorded + "/summary.json"));
  CHECK(recordings(plain).empty());

  for (const std::uint64_t seed : {1u, 2u}) {
    const auto log = tasks::peg_ring::readRunLog(recorded + "/runs/bls-seed" + std::to_string(seed) + ".jsonl");
    REQUIRE(log.trials.size() == 3);
    for (const auto& trial : log.trials) {
      char name[64];
      std::snprintf(name, sizeof name, "/runs/bls-seed%llu.i%03d", static_cast<unsigned long long>(seed), trial.insertion);
      const auto rec = tasks::readTrialRecording(recorded + name + ".rec");
      INFO(name);
      // Frame k at trial time k / 100 s (the first at the first physics step, 1 ms), up to the trial's end.
      CHECK(rec.frame_count == static_cast<std::size_t>(std::floor(trial.sim_time_s * 100 + 1e-6)) + 1);
      const int t = rec.offset("t_s");
      CHECK(rec.frames[t] == Approx(0.001).margin(1e-6));
      for (std::size_t k = 1; k < rec.frame_count; ++k)
        REQUIRE(rec.frames[k * rec.stride + t] == Approx(0.01 * static_cast<double>(k)).margin(1e-5));
      CHECK(rec.header.at("trial").at("attempts") == trial.attempts);
      // The peg hangs under the flange: the centres of flange and peg are half of each height apart.
      const int tool = rec.offset("pose:tool"), flange = rec.offset("pose:flange");
      for (std::size_t k = 0; k < rec.frame_count; k += 37)
        CHECK(rec.frames[k * rec.stride + flange + 2] - rec.frames[k * rec.stride + tool + 2] == Approx(0.05).margin(2e-4));
      // Contacts happen, and their count agrees with the contact array.
      std::size_t contacts = 0;
      for (std::size_t k = 0; k < rec.frame_count; ++k) contacts += static_cast<std::size_t>(rec.frames[k * rec.stride + 1]);
      CHECK(contacts == rec.contacts.size() / 6);
      CHECK(contacts > 0);

      // The .btlog holds the recording's tick trace, transition for transition.
      const bt::BtLog btlog = bt::readBtLog(recorded + name + ".btlog");
      const auto& transitions = rec.header.at("tree").at("transitions");
      REQUIRE(btlog.records.size() == transitions.size());
      for (std::size_t i = 0; i < btlog.records.size(); ++i) {
        CHECK(btlog.records[i].t_us == static_cast<std::uint64_t>(std::llround(transitions[i][0].get<double>() * 1e6)));
        CHECK(btlog.records[i].uid == transitions[i][1].get<int>() + 1);
        CHECK(static_cast<int>(btlog.records[i].status) == transitions[i][2].get<int>());
      }
      CHECK(btlog.xml.find("<Parallel name=\"insert_and_watch\" _uid=\"") != std::string::npos);
    }
  }

  const auto page = dir.file("page.html");
  const auto v = runHarness("view '" + recorded + "' --out '" + page + "'");
  REQUIRE(v.exit_code == 0);
  CHECK_THAT(v.output, Catch::Contains("6 recorded trial(s)"));
  const std::string html = test_support::readAll(page);
  CHECK(html.find("src=\"http") == std::string::npos);  // offline: nothing loaded from elsewhere
  CHECK(html.find("@DATA@") == std::string::npos);
  CHECK(html.find("\"id\":\"bls-seed2:1\"") != std::string::npos);
  const auto one = runHarness("view '" + recorded + "' --trial 2:1 --out '" + dir.file("one.html") + "'");
  REQUIRE(one.exit_code == 0);
  CHECK_THAT(one.output, Catch::Contains("1 recorded trial(s)"));
}

TEST_CASE("record selections pick exactly the trials they name") {
  test_support::TempDir dir;
  REQUIRE(shortRun(dir.file("first"), "first:1").exit_code == 0);
  CHECK(recordings(dir.file("first")) == std::vector<std::string>{"bls-seed1.i000.btlog", "bls-seed1.i000.rec",
                                                                  "bls-seed2.i000.btlog", "bls-seed2.i000.rec"});
  REQUIRE(shortRun(dir.file("ids"), "2:2,1:1").exit_code == 0);
  CHECK(recordings(dir.file("ids")) == std::vector<std::string>{"bls-seed1.i001.btlog", "bls-seed1.i001.rec",
                                                                "bls-seed2.i002.btlog", "bls-seed2.i002.rec"});
  // failed: the trials that did not succeed, and only those.
  REQUIRE(shortRun(dir.file("failed"), "failed --set trials.max_attempts=1").exit_code == 0);
  std::vector<std::string> failed;
  for (const std::uint64_t seed : {1u, 2u})
    for (const auto& t : tasks::peg_ring::readRunLog(dir.file("failed") + "/runs/bls-seed" + std::to_string(seed) + ".jsonl").trials) {
      if (t.success) continue;
      char name[64];
      std::snprintf(name, sizeof name, "bls-seed%llu.i%03d.", static_cast<unsigned long long>(seed), t.insertion);
      failed.push_back(std::string(name) + "btlog");
      failed.push_back(std::string(name) + "rec");
    }
  CHECK(recordings(dir.file("failed")) == failed);
}

TEST_CASE("bad --record and view input is one line with exit code 2") {
  test_support::TempDir dir;
  for (const char* spec : {"sometimes", "first:0", "first:x", "3", "3:", ":4", "1:2,", "-1:2"}) {
    const auto r = shortRun(dir.file(std::string("bad-") + spec), std::string("'") + spec + "'");
    INFO(spec << ": " << r.output);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.output, Catch::Contains("--record"));
    CHECK(!fs::exists(dir.file(std::string("bad-") + spec)));  // refused before anything is written
  }
  const auto missing = runHarness("view '" + dir.file("nowhere") + "' --out '" + dir.file("x.html") + "'");
  CHECK(missing.exit_code == 2);
  CHECK_THAT(missing.output, Catch::Contains("not a result directory"));
  fs::create_directories(dir.file("res/runs"));
  dir.write("res/runs/r-seed1.i000.rec", "SKREC01\n\x10\0\0\0{\"kind\":\"trial\"}   ");
  const auto bad = runHarness("view '" + dir.file("res") + "' --out '" + dir.file("x.html") + "'");
  CHECK(bad.exit_code == 2);
  CHECK_THAT(bad.output, Catch::Contains("r-seed1.i000.rec"));
  CHECK(!fs::exists(dir.file("x.html")));
  dir.write("res/runs/r-seed1.i000.rec", "");
  CHECK(runHarness("view '" + dir.file("res") + "' --out '" + dir.file("x.html") + "'").exit_code == 2);
  fs::remove(dir.file("res/runs/r-seed1.i000.rec"));
  const auto unknown = runHarness("view '" + dir.file("res") + "' --trial 1:0 --out '" + dir.file("x.html") + "'");
  CHECK(unknown.exit_code == 2);
  CHECK_THAT(unknown.output, Catch::Contains("no recorded trial '1:0'"));
}

TEST_CASE("recording a wiping run changes none of its files and records the run whole at 100 Hz") {
  test_support::TempDir dir;
  // The nominal experiment cut at 6 s of simulation: the approach, the first stroke's press and its drive.
  const auto wipe = [&](const std::string& out, const std::string& record) {
    return runHarness("run '" + test_support::sourceDir() + "/experiments/wiping/nominal.json' --out '" + out +
                      "' --seeds 1..1 --quiet --set max_sim_time_s=6" + (record.empty() ? "" : " --record " + record));
  };
  const std::string plain = dir.file("plain"), recorded = dir.file("recorded");
  REQUIRE(wipe(plain, "").exit_code == 0);
  REQUIRE(wipe(recorded, "first:1").exit_code == 0);
  CHECK(test_support::readAll(plain + "/summary.json") == test_support::readAll(recorded + "/summary.json"));
  for (const char* file : {"wiping_nominal-seed1.jsonl", "wiping_nominal-seed1-path.csv", "wiping_nominal-seed1-parts.csv"})
    CHECK(test_support::readAll(plain + "/runs/" + file) == test_support::readAll(recorded + "/runs/" + file));
  CHECK(recordings(plain).empty());
  REQUIRE(recordings(recorded) == std::vector<std::string>{"wiping_nominal-seed1.i000.btlog", "wiping_nominal-seed1.i000.rec"});

  const auto rec = tasks::readTrialRecording(recorded + "/runs/wiping_nominal-seed1.i000.rec");
  const auto& h = rec.header;
  CHECK(h.at("task") == "wiping");
  CHECK(h.at("run_id") == "wiping_nominal-seed1");
  // Frame k at k / 100 s from the world's start (frame 0 before the first step) to the 6 s cut.
  CHECK(rec.frame_count == 601);
  for (std::size_t k = 0; k < rec.frame_count; ++k)
    REQUIRE(rec.frames[k * rec.stride + rec.offset("t_s")] == Approx(0.01 * static_cast<double>(k)).margin(1e-5));
  // Every part is a posed body; the pad presses (a contact force and a wrench) and moves along the stroke.
  int parts = 0;
  for (const auto& b : h.at("bodies"))
    if (b.at("name").get<std::string>().rfind("part", 0) == 0) ++parts;
  CHECK(parts == h.at("trial").at("parts").get<int>());
  CHECK(parts > 0);
  for (int i = 0; i < parts; ++i) CHECK_NOTHROW(rec.offset("pose:part" + std::to_string(i)));
  const int tool = rec.offset("pose:tool"), wrench = rec.offset("wrench_measured");
  const auto at = [&](std::size_t k, int channel) -> double { return rec.frames[k * rec.stride + static_cast<std::size_t>(channel)]; };
  double travel = 0, press = 0;
  for (std::size_t k = 0; k < rec.frame_count; ++k) {
    travel = std::max(travel, std::hypot(at(k, tool) - at(0, tool), at(k, tool + 1) - at(0, tool + 1)));
    press = std::max(press, std::hypot(at(k, wrench), at(k, wrench + 1), at(k, wrench + 2)));
  }
  CHECK(travel > 0.05);
  CHECK(press > h.at("thresholds").at("contact_threshold_n").get<double>());
  CHECK(!rec.contacts.empty());
  const bt::BtLog btlog = bt::readBtLog(recorded + "/runs/wiping_nominal-seed1.i000.btlog");
  CHECK(btlog.records.size() == h.at("tree").at("transitions").size());
  CHECK(!btlog.records.empty());

  const auto v = runHarness("view '" + recorded + "' --out '" + dir.file("page.html") + "'");
  REQUIRE(v.exit_code == 0);
  CHECK_THAT(v.output, Catch::Contains("1 recorded trial(s)"));
}
