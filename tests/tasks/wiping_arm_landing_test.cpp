// A stroke on the 7-DoF arm whose landing point lies on a part (the camera placed it elsewhere or missed it):
// the approach meets the part's top, 15 mm above the table. Without a landing check the pad takes that contact
// for the table and wipes on top of the part, carrying it along in stick-slip (nominal_arm seeds 1 and 10:
// 1.7-1.9 N RMS per run, nine tenths of it from such strokes). force.max_landing_height_m makes the stroke
// lift clear, move back by the pad's depth and a part, and land on the table behind it.
#include <catch2/catch.hpp>
#include <cmath>

#include "common/json_file.hpp"
#include "sim/world.hpp"
#include "tasks/wiping/wiping_controller.hpp"
#include "wiping_fixture.hpp"

namespace {

using namespace tasks::wiping;

struct PartLandingRun {
  double rms_error_n = 0, max_press_z_m = -1, part_shift_m = 0;
  long long samples = 0;
  int relandings = 0;
  bool completed = false;
};

PartLandingRun armStrokeOverPart(double max_landing_height_m) {
  common::Json arm = common::readJsonFile(wiping_test::sourcePath("worlds/robots/arm7.json"));
  arm.erase("kind");
  arm["urdf"] = wiping_test::sourcePath("worlds/robots/arm7.urdf");
  // One part at (0.45, 0): under the pad's footprint (4 cm along the sweep) when it lands at x = 0.44.
  const sim::WorldSpec world_spec = sim::loadWorldSpec(
      wiping_test::sourcePath("worlds/tabletop.json"),
      {"parts.count=1", "parts.region_min_m=[0.45,0.0]", "parts.region_max_m=[0.4501,0.0001]", "robot=" + arm.dump()});
  sim::World world(world_spec, 1);
  const Eigen::Vector2d from(0.44, 0.0), to(0.70, 0.0);
  wiping_test::StrokeRig rig(world, from, to, 10.0, 3.0);
  rig.setup.force.max_landing_height_m = max_landing_height_m;
  WipingController controller(rig.setup, world);
  const Eigen::Vector3d part_start = world.groundTruth().pose("part0").translation();
  controller.startStroke(from, to);

  PartLandingRun run;
  double sq = 0, contact_s = -1;
  for (int i = 0; i < 20000 && controller.strokeStatus() == SkillStatus::Running; ++i) {
    controller.step();
    world.step();
    if (!controller.strokePressing()) continue;
    if (contact_s < 0) contact_s = world.time_s();
    if (world.time_s() - contact_s < rig.setup.force.settle_s) continue;
    const double error_n = controller.trueNormalForce_n() - rig.setup.force.contact_force_n;
    sq += error_n * error_n;
    ++run.samples;
    run.max_press_z_m = std::max(run.max_press_z_m, controller.padPosition_m().z());
  }
  run.completed = controller.strokeStatus() == SkillStatus::Success;
  run.rms_error_n = std::sqrt(sq / static_cast<double>(std::max(1LL, run.samples)));
  run.relandings = controller.stats().relandings;
  run.part_shift_m = (world.groundTruth().pose("part0").translation() - part_start).head<2>().norm();
  return run;
}

}  // namespace

TEST_CASE("on the arm a stroke that lands on a part lands again behind it and presses on the table",
          "[wiping][robot]") {
  const PartLandingRun guarded = armStrokeOverPart(0.005);
  const PartLandingRun unguarded = armStrokeOverPart(0.0);
  INFO("guarded: " << guarded.relandings << " relandings, RMS error " << guarded.rms_error_n << " N over "
                   << guarded.samples << " samples, pad up to " << guarded.max_press_z_m << " m while pressing, part moved "
                   << guarded.part_shift_m << " m");
  INFO("unguarded: RMS error " << unguarded.rms_error_n << " N, pad up to " << unguarded.max_press_z_m
                               << " m while pressing, part moved " << unguarded.part_shift_m << " m");
  REQUIRE(guarded.completed);
  REQUIRE(guarded.samples > 1000);
  CHECK(guarded.relandings == 1);
  CHECK(guarded.max_press_z_m < 0.002);  // on the table (the part is 15 mm tall)
  CHECK(guarded.rms_error_n < 0.3);
  CHECK(guarded.part_shift_m > 0.2);  // and the stroke still pushed the part ahead of it
  // The test can tell: without the check the pad wipes on top of the part.
  CHECK(unguarded.max_press_z_m > 0.01);
  CHECK(unguarded.rms_error_n > 0.3);
}
