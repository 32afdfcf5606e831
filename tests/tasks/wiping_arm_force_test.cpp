// Skill 3's force loop with the pad on the 7-DoF arm (worlds/robots/arm7.json) on a flat table: the steady
// pad force, read from the true contact force at the F/T joint, against the set point. The operational-space
// law (the arm's file) makes the tool behave like the free flange; the Jacobian-transpose law beside it shows
// the test can tell (the arm's own 13-25 kg of Cartesian mass along z on the same spring and damper).
#include <catch2/catch.hpp>
#include <cmath>

#include "common/json_file.hpp"
#include "sim/world.hpp"
#include "tasks/wiping/wiping_controller.hpp"
#include "wiping_fixture.hpp"

namespace {

using namespace tasks::wiping;

struct ArmStrokeForce {
  double rms_error_n = 0, mean_n = 0;
  bool completed = false;
  long long samples = 0;
};

// The tabletop world without parts, with arm7 inline and its control law chosen.
sim::WorldSpec armTabletop(bool inertia_shaping) {
  common::Json arm = common::readJsonFile(wiping_test::sourcePath("worlds/robots/arm7.json"));
  arm.erase("kind");
  arm["urdf"] = wiping_test::sourcePath("worlds/robots/arm7.urdf");
  arm["inertia_shaping"] = inertia_shaping;
  return sim::loadWorldSpec(wiping_test::sourcePath("worlds/tabletop.json"), {"parts.count=0", "robot=" + arm.dump()});
}

ArmStrokeForce armStrokeForce(bool inertia_shaping, const Eigen::Vector2d& from, const Eigen::Vector2d& to) {
  const sim::WorldSpec world_spec = armTabletop(inertia_shaping);
  sim::World world(world_spec, 1);
  const wiping_test::StrokeRig rig(world, from, to, 10.0, 3.0);
  const WipingSetup& setup = rig.setup;
  WipingController controller(setup, world);
  controller.startStroke(from, to);

  ArmStrokeForce run;
  double sum = 0, sq = 0, contact_s = -1;
  for (int i = 0; i < 20000 && controller.strokeStatus() == SkillStatus::Running; ++i) {
    controller.step();
    world.step();
    if (!controller.strokePressing()) continue;
    if (contact_s < 0) contact_s = world.time_s();
    if (world.time_s() - contact_s < setup.force.settle_s) continue;
    const double error_n = controller.trueNormalForce_n() - setup.force.contact_force_n;
    sum += error_n;
    sq += error_n * error_n;
    ++run.samples;
  }
  run.completed = controller.strokeStatus() == SkillStatus::Success;
  const double n = static_cast<double>(std::max(1LL, run.samples));
  run.mean_n = setup.force.contact_force_n + sum / n;
  run.rms_error_n = std::sqrt(sq / n);
  return run;
}

}  // namespace

TEST_CASE("on the arm the steady pad force stays within 0.3 N RMS of its 10 N set point", "[wiping][robot]") {
  // Along x (the nominal sweep) and along y (the rotated one), where the arm is well away from its limits.
  const bool along_x = GENERATE(true, false);
  const Eigen::Vector2d from = along_x ? Eigen::Vector2d(0.40, 0.0) : Eigen::Vector2d(0.5, -0.15);
  const Eigen::Vector2d to = along_x ? Eigen::Vector2d(0.70, 0.0) : Eigen::Vector2d(0.5, 0.15);
  const ArmStrokeForce shaped = armStrokeForce(true, from, to);
  const ArmStrokeForce transpose = armStrokeForce(false, from, to);
  INFO((along_x ? "along x" : "along y") << ": operational space mean " << shaped.mean_n << " N, RMS error "
                                          << shaped.rms_error_n << " N over " << shaped.samples
                                          << " samples; Jacobian transpose mean " << transpose.mean_n
                                          << " N, RMS error " << transpose.rms_error_n << " N");
  REQUIRE(shaped.completed);
  REQUIRE(shaped.samples > 1000);
  CHECK(shaped.rms_error_n < 0.3);
  CHECK(std::abs(shaped.mean_n - 10.0) < 0.1);
  // The test can tell: with the arm's own inertia on the tool the same stroke misses the bound.
  CHECK(transpose.rms_error_n > 0.3);
}
