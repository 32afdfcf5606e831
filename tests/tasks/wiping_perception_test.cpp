// The tree decides from the camera's detections only: with the simulator's truth replaced by garbage once
// the layout is made, a camera run still cleans the table, while the oracle (which reads the truth) is
// fooled. Metrics keep the real truth.
#include <catch2/catch.hpp>

#include "tasks/wiping/run.hpp"
#include "wiping_fixture.hpp"

namespace {

using namespace tasks::wiping;

/// Every part "lies" in the far corner of the end zone of the +x sweep.
void garbage(sim::GroundTruth& truth) {
  for (std::size_t i = 0; i < truth.body_names.size(); ++i)
    if (truth.body_names[i].rfind("part", 0) == 0) truth.body_poses[i] = Eigen::Translation3d(0.95, 0.45, 0.0075);
}

WipingTrialOptions tampered() {
  WipingTrialOptions o;
  o.corrupt_truth = garbage;
  return o;
}

}  // namespace

TEST_CASE("wiping with the camera cleans the table when the truth is garbage", "[wiping][perception]") {
  const auto spec = loadWipingSpec(wiping_test::sourcePath("experiments/wiping/nominal.json"));
  REQUIRE(spec.perception.source == PerceptionSource::camera);
  const WipingRunResult r = runWipingTrial(spec, 1, tampered());
  INFO(resultToJson(r).dump());
  CHECK(r.success);
  CHECK(r.parts_in_zone == 24);
  CHECK(r.detection.frames > 100);
  CHECK(r.detection.recall() > 0.9);
}

TEST_CASE("wiping with the oracle is fooled by garbage truth (the corruption reaches a truth reader)",
          "[wiping][perception]") {
  test_support::TempDir dir;
  const auto skills = wiping_test::writeSkills(dir);
  const auto path = wiping_test::writeExperiment(dir, skills, R"("perception": {"source": "oracle"})");
  const std::vector<std::string> strip = {"world.parts.count=4", "world.parts.region_min_m=[0.42,-0.02]",
                                          "world.parts.region_max_m=[0.58,0.02]", "max_sim_time_s=30"};
  const auto spec = loadWipingSpec(path, strip);
  const WipingRunResult honest = runWipingTrial(spec, 1);
  CHECK(honest.success);
  const WipingRunResult fooled = runWipingTrial(spec, 1, tampered());
  CHECK(fooled.tree_status == "SUCCESS");  // the tree believes the table is clean at once
  CHECK(fooled.stats.strokes_started == 0);
  CHECK_FALSE(fooled.success);             // the real truth says otherwise
  CHECK(fooled.parts_in_zone == 0);
}

TEST_CASE("wiping rejects a camera perception on a world without a camera", "[wiping][perception]") {
  test_support::TempDir dir;
  const auto skills = wiping_test::writeSkills(dir);
  common::Json world = common::readJsonFile(wiping_test::sourcePath("worlds/tabletop.json"));
  world.erase("camera");
  const std::string world_path = dir.write("blind.json", world.dump());
  common::Json experiment = common::readJsonFile(wiping_test::writeExperiment(dir, skills));
  experiment["world"] = world_path;
  const std::string path = dir.write("blind_experiment.json", experiment.dump());
  try {
    loadWipingSpec(path);
    FAIL("expected an InputError");
  } catch (const common::InputError& e) {
    CHECK_THAT(std::string(e.what()), Catch::Contains("camera"));
  }
}
