// Bad wiping experiment files: one clear InputError naming the file and the key.
#include <catch2/catch.hpp>

#include "tasks/wiping/spec.hpp"
#include "wiping_fixture.hpp"

namespace {

std::string errorOf(const std::string& extra, const std::vector<std::string>& sets = {}) {
  test_support::TempDir dir;
  const auto skills = wiping_test::writeSkills(dir);
  const auto path = wiping_test::writeExperiment(dir, skills, extra);
  try {
    tasks::wiping::loadWipingSpec(path, sets);
  } catch (const common::InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("wiping experiment files parse with defaults", "[wiping]") {
  test_support::TempDir dir;
  const auto skills = wiping_test::writeSkills(dir);
  const auto spec = tasks::wiping::loadWipingSpec(wiping_test::writeExperiment(dir, skills));
  CHECK(spec.force.contact_force_n == 10.0);
  CHECK(spec.motion.transfer_height_scale == 2.0);
  CHECK(spec.disturbances.empty());
}

TEST_CASE("wiping experiment errors name the key", "[wiping]") {
  CHECK_THAT(errorOf(R"("cleaning": {"strat_m": [0, 0]})"), Catch::Contains("cleaning.strat_m"));
  CHECK_THAT(errorOf(R"("cleaning": {"start_m": [0.3, 0], "end_m": [0.31, 0]})"), Catch::Contains("cleaning.end_m"));
  CHECK_THAT(errorOf(R"("force": {"contact_force_n": 2, "contact_threshold_n": 3})"),
             Catch::Contains("force.contact_threshold_n"));
  CHECK_THAT(errorOf(R"("disturbances": [{"type": "push"}])"), Catch::Contains("disturbances[0].type"));
  CHECK_THAT(errorOf(R"("disturbances": [{"type": "drag", "displacement_m": [0, 2, 0]}])"),
             Catch::Contains("displacement_m"));
  CHECK_THAT(errorOf("", {"max_sim_time_s=-1"}), Catch::Contains("max_sim_time_s"));
  CHECK_THAT(errorOf("", {"world.tool.type=peg"}), Catch::Contains("tool."));
  CHECK_THAT(errorOf("", {"task=peg_ring"}), Catch::Contains("task"));
}
