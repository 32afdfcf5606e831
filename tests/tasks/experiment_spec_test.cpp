// The experiment file format: defaults, overrides (experiment and world), sweeps, and clear errors.
#include <catch2/catch.hpp>

#include "experiment_fixture.hpp"
#include "tasks/peg_ring/spec.hpp"

using Catch::Matchers::Contains;
using tasks_test::writeExperiment;

namespace {

tasks::peg_ring::PegRingSpec pointSpec(const tasks::ExperimentSource& source, const tasks::SweepPoint& point) {
  return tasks::peg_ring::parsePegRingDocument(tasks::sourceForPoint(source, point));
}

}  // namespace

TEST_CASE("a minimal experiment parses with documented defaults") {
  test_support::TempDir dir;
  const auto spec = tasks_test::loadDocument(writeExperiment(dir));
  CHECK(spec.header.name == "t");
  CHECK(spec.policy.type == tasks::peg_ring::PolicyType::Spiral);
  CHECK(spec.header.seeds.first == 3);
  CHECK(spec.header.seeds.count == 2);
  CHECK(spec.trials.max_attempts == 7);
  CHECK(spec.table.checkpoints == std::vector<int>{0, 5, 10, 20, 50, 100});
  CHECK(spec.totalInsertions() == 105);  // 100 + the window, beyond the 4 learning trials
  CHECK(spec.header.skill_paths.at("descend") == (dir.path() / "s2.json").string());
  CHECK(spec.header.world_document.at("contact").at("model") == "linear");
}

TEST_CASE("set overrides reach the experiment and under world the world file") {
  test_support::TempDir dir;
  const auto spec = tasks_test::loadDocument(
      writeExperiment(dir), {"policy.type=random", "world.contact.model=hunt_crossley", "trials.max_attempts=9"});
  CHECK(spec.policy.type == tasks::peg_ring::PolicyType::Random);
  CHECK(spec.trials.max_attempts == 9);
  CHECK(spec.header.world_document.at("contact").at("model") == "hunt_crossley");
  CHECK(spec.header.experiment_document.at("policy").at("type") == "random");
}

TEST_CASE("world_overrides in the experiment apply to its world before --set does") {
  test_support::TempDir dir;
  const auto path = writeExperiment(dir, R"(, "world_overrides": ["contact.model=hunt_crossley", "dt_s=0.0005"])");
  const auto spec = tasks_test::loadDocument(path);
  CHECK(spec.header.world_document.at("contact").at("model") == "hunt_crossley");
  CHECK(spec.header.world_document.at("dt_s") == 0.0005);
  CHECK(tasks_test::loadDocument(path, {"world.dt_s=0.002"}).header.world_document.at("dt_s") == 0.002);
  // Changing the world file keeps the experiment's overrides on the new file.
  dir.write("world2.json", R"({"kind": "world", "contact": {"model": "rigid"}, "dt_s": 0.001})");
  const auto moved = tasks_test::loadDocument(path, {"world=world2.json"});
  CHECK(moved.header.world_document.at("contact").at("model") == "hunt_crossley");
}

TEST_CASE("torque_direction's step defaults to the calibration radius") {
  test_support::TempDir dir;
  const auto path = writeExperiment(dir);
  const auto by_default =
      tasks_test::loadDocument(path, {"policy.type=torque_direction", "policy.calibration_radius_m=0.003"});
  CHECK(by_default.policy.type == tasks::peg_ring::PolicyType::TorqueDirection);
  CHECK(by_default.policy.torque_step_m == 0.003);
  CHECK(tasks_test::loadDocument(path, {"policy.torque_step_m=0.0011"}).policy.torque_step_m == 0.0011);
}

TEST_CASE("bad experiment input names the file and the key") {
  test_support::TempDir dir;
  const auto expect = [&](const std::string& extra, const std::vector<std::string>& sets, const std::string& what) {
    INFO(extra << " " << what);
    const auto path = writeExperiment(dir, extra);
    try {
      tasks_test::loadDocument(path, sets);
      FAIL("no error");
    } catch (const common::InputError& e) {
      CHECK_THAT(e.what(), Contains(what));
    }
  };
  expect(R"(, "typo_key": 1)", {}, "typo_key");
  expect(R"(, "sensing": {"contact_threshold_n": -1})", {}, "sensing.contact_threshold_n");
  expect(R"(, "table": {"checkpoints": [0, 10, 5]})", {}, "table.checkpoints");
  expect(R"(, "disturbances": [{"type": "quake"}])", {}, "disturbances[0].type");
  expect("", {"policy.type=magic"}, "policy.type");
  expect("", {"policy.spiral_pitch_m=0.002"}, "clearance");
  expect("", {"trials.max_attempts=0"}, "trials.max_attempts");
  expect("", {"nosuch.key=1"}, "--set");
  expect("", {"tree=missing.xml"}, "tree");
  expect(R"(, "world_overrides": ["dt_s"])", {}, "world_overrides");
  expect(R"(, "world_overrides": "dt_s=1")", {}, "world_overrides");
  expect(R"(, "world_overrides": ["nosuch.key=1"])", {}, "world_overrides");
  expect(R"(, "sensing": {"success_rule": "vibes"})", {}, "sensing.success_rule': expected one of");
  expect(R"(, "sensing": {"success_rule": "depth", "success_depth_m": 0})", {}, "'depth' needs success_depth_m > 0");
  expect(R"(, "motion": {"settle_s": 0.1, "contact_approach": {"press_ramp_s": 0.06}})", {},
         "motion.contact_approach.press_ramp_s");
  expect(R"(, "motion": {"contact_approach": {"speed_m_per_s": 0.5}})", {}, "motion.contact_approach.speed_m_per_s");
  expect(R"(, "motion": {"contact_approach": {"sped_m_per_s": 0.01}})", {}, "sped_m_per_s");
  expect(R"(, "motion": {"contact_approach": {"above_floor_m": 0.05}})", {}, "motion.contact_approach.above_floor_m");
}

TEST_CASE("the contact approach is off unless the motion section sets its speed") {
  test_support::TempDir dir;
  CHECK_FALSE(tasks_test::loadDocument(writeExperiment(dir)).motion.contact_approach.on());
  const auto on =
      tasks_test::loadDocument(writeExperiment(dir, R"(, "motion": {"contact_approach": {"speed_m_per_s": 0.01}})"));
  CHECK(on.motion.contact_approach.on());
  CHECK(on.motion.contact_approach.below_top_m == 0.002);
  CHECK(on.motion.contact_approach.press_ramp_s == 0.0);
  CHECK(on.motion.contact_approach.above_floor_m == 0.0);  // in the hole the skill lands on the floor
}

TEST_CASE("the success rule defaults to the paper's force rule; depth is chosen by name") {
  test_support::TempDir dir;
  CHECK(tasks_test::loadDocument(writeExperiment(dir)).sensing.success_rule == tasks::peg_ring::SuccessRule::Force);
  const auto depth = tasks_test::loadDocument(writeExperiment(dir, R"(, "sensing": {"success_rule": "depth"})"));
  CHECK(depth.sensing.success_rule == tasks::peg_ring::SuccessRule::Depth);
  CHECK(std::string(tasks::peg_ring::successRuleName(depth.sensing.success_rule)) == "depth");
}

TEST_CASE("a sweep expands into the product of its axes in file order") {
  test_support::TempDir dir;
  const auto path = writeExperiment(
      dir, R"(, "sweep": {"policy.type": ["spiral", "random"], "world.contact.model": ["linear", "rigid", "hunt_crossley"]})");
  const auto source = tasks::loadExperimentSource(path);
  const auto spec = tasks::peg_ring::parsePegRingDocument(source);
  const auto points = tasks::expandSweep(spec.header.sweep);
  REQUIRE(points.size() == 6);
  CHECK(points[0].name == "policy.type=spiral,world.contact.model=linear");
  CHECK(points[5].name == "policy.type=random,world.contact.model=hunt_crossley");
  const auto p4 = pointSpec(source, points[4]);
  CHECK(p4.policy.type == tasks::peg_ring::PolicyType::Random);
  CHECK(p4.header.world_document.at("contact").at("model") == "rigid");
  CHECK(tasks::expandSweep(tasks_test::loadDocument(writeExperiment(dir)).header.sweep).size() == 1);
}

TEST_CASE("a sweep value that is an object sets several keys in one group") {
  test_support::TempDir dir;
  const auto path = writeExperiment(
      dir, R"(, "sweep": {"policy": [{"type": "bls", "inputs": "raw"}, {"type": "bls_rr", "inputs": "contact_polar", "search_disk_clip": false}, {"type": "oracle"}]})");
  const auto source = tasks::loadExperimentSource(path);
  const auto spec = tasks::peg_ring::parsePegRingDocument(source);
  const auto points = tasks::expandSweep(spec.header.sweep);
  REQUIRE(points.size() == 3);
  CHECK(points[0].name == "policy.inputs=raw,policy.type=bls");
  CHECK(points[1].name == "policy.inputs=contact_polar,policy.search_disk_clip=false,policy.type=bls_rr");
  CHECK(points[2].name == "policy.type=oracle");
  const auto p1 = pointSpec(source, points[1]);
  CHECK(p1.policy.type == tasks::peg_ring::PolicyType::BlsRecursiveRidge);
  CHECK(p1.policy.inputs == "contact_polar");
  CHECK_FALSE(p1.policy.search_disk_clip);
  const auto p2 = pointSpec(source, points[2]);
  CHECK(p2.policy.inputs == "raw");  // the file's (default) value: the object sets only its own members
  CHECK(p2.policy.search_disk_clip);
}

TEST_CASE("the sweep axis 'groups' takes objects of whole key paths") {
  test_support::TempDir dir;
  const auto path = writeExperiment(
      dir, R"(, "sweep": {"groups": [{"policy.type": "bls_rr"}, {"policy.type": "random", "trials.insertions": 9}]})");
  const auto source = tasks::loadExperimentSource(path);
  const auto points = tasks::expandSweep(tasks::peg_ring::parsePegRingDocument(source).header.sweep);
  REQUIRE(points.size() == 2);
  CHECK(points[0].name == "policy.type=bls_rr");
  CHECK(points[1].name == "policy.type=random,trials.insertions=9");
  const auto p1 = pointSpec(source, points[1]);
  CHECK(p1.policy.type == tasks::peg_ring::PolicyType::Random);
  CHECK(p1.trials.insertions == 9);
  CHECK(pointSpec(source, points[0]).trials.insertions == 4);
}

TEST_CASE("a 'groups' entry's name labels its group and sets nothing") {
  test_support::TempDir dir;
  const auto path = writeExperiment(dir, R"(, "sweep": {"groups": [{"name": "rr", "policy.type": "bls_rr"},
                                                                  {"policy.type": "random", "trials.insertions": 9}]})");
  const auto source = tasks::loadExperimentSource(path);
  const auto points = tasks::expandSweep(tasks::peg_ring::parsePegRingDocument(source).header.sweep);
  REQUIRE(points.size() == 2);
  CHECK(points[0].name == "rr");
  CHECK(points[0].assignments == std::vector<std::string>{"policy.type=\"bls_rr\""});
  CHECK(points[1].name == "policy.type=random,trials.insertions=9");  // unnamed: its key=value list
  CHECK(pointSpec(source, points[0]).policy.type == tasks::peg_ring::PolicyType::BlsRecursiveRidge);
}

TEST_CASE("a bad or duplicate group name is an error naming the entry") {
  const std::vector<std::pair<std::string, std::string>> bad = {
      {R"([{"name": "a", "policy.type": "bls"}, {"name": "a", "policy.type": "random"}])", "groups 0 and 1"},
      {R"([{"name": "x=y", "policy.type": "bls"}])", "not a group name"},
      {R"([{"name": "two words", "policy.type": "bls"}])", "not a group name"},
      {R"([{"name": "", "policy.type": "bls"}])", "not a group name"},
      {R"([{"name": 3, "policy.type": "bls"}])", "expected a string"},
      {R"([{"name": "alone"}])", "sets nothing"}};
  for (const auto& [groups, message] : bad) {
    INFO(groups);
    test_support::TempDir dir;
    const auto path = writeExperiment(dir, R"(, "sweep": {"groups": )" + groups + "}");
    try {
      tasks_test::loadDocument(path);
      FAIL("expected an InputError");
    } catch (const common::InputError& e) {
      CHECK_THAT(std::string(e.what()), Contains(path) && Contains(message) && Contains("sweep.groups["));
    }
  }
}

TEST_CASE("seed ranges are inclusive and reject nonsense") {
  CHECK(tasks::parseSeedRange("3..5") == std::vector<std::uint64_t>{3, 4, 5});
  CHECK(tasks::parseSeedRange("7") == std::vector<std::uint64_t>{7});
  for (const char* bad : {"5..3", "a..b", "", "1..", "-1..2", "0..100000", "9007199254740993"}) CHECK_THROWS_AS(tasks::parseSeedRange(bad), common::InputError);
}
