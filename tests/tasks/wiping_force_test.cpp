// Skill 3's hybrid control on a flat table (no parts): the pad slides along a stroke while the normal
// force loop holds the set force. The physics decides the force; the test only reads the true contact
// force at the F/T joint, never the controller's own numbers.
#include <catch2/catch.hpp>
#include <cmath>

#include "sim/world.hpp"
#include "tasks/wiping/wiping_controller.hpp"
#include "wiping_fixture.hpp"

namespace {

using namespace tasks::wiping;

struct StrokeRun {
  double rms_error_n = 0, mean_n = 0, max_deviation_m = 0;
  double friction_lag_m = 0;  ///< the impedance's static deflection under sliding friction, mu F_d / K
  bool completed = false;
  long long samples = 0;
};

StrokeRun runFlatStroke(double set_force_n, const Eigen::Vector2d& from, const Eigen::Vector2d& to) {
  const sim::WorldSpec world_spec =
      sim::loadWorldSpec(wiping_test::sourcePath("worlds/tabletop.json"), {"parts.count=0"});
  sim::World world(world_spec, 1);
  const wiping_test::StrokeRig rig(world, from, to, set_force_n, 0.3 * set_force_n);
  const WipingSetup& setup = rig.setup;
  WipingController controller(setup, world);
  controller.startStroke(from, to);

  StrokeRun run;
  const double mu = std::sqrt(world_spec.materials.at(world_spec.tool.material).friction *
                              world_spec.materials.at(world_spec.table.material).friction);
  run.friction_lag_m = mu * set_force_n / world_spec.impedance.stiffness_n_per_m.head<2>().minCoeff();
  double sum = 0, sq = 0, contact_s = -1;
  for (int i = 0; i < 20000 && controller.strokeStatus() == SkillStatus::Running; ++i) {
    controller.step();
    world.step();
    if (!controller.strokePressing()) continue;
    if (contact_s < 0) contact_s = world.time_s();
    run.max_deviation_m = std::max(run.max_deviation_m, controller.trackDeviation_m());
    if (world.time_s() - contact_s < setup.force.settle_s) continue;
    const double f = controller.trueNormalForce_n();
    sum += f;
    sq += (f - set_force_n) * (f - set_force_n);
    ++run.samples;
  }
  run.completed = controller.strokeStatus() == SkillStatus::Success;
  run.mean_n = sum / static_cast<double>(std::max(1LL, run.samples));
  run.rms_error_n = std::sqrt(sq / static_cast<double>(std::max(1LL, run.samples)));
  return run;
}

}  // namespace

TEST_CASE("wiping force regulation holds the set force within 15 percent RMS on a flat table", "[wiping]") {
  const double set_force_n = GENERATE(5.0, 10.0, 20.0);
  // Along x and along y: the pad turns with the sweep, the law must not care.
  const bool along_x = GENERATE(true, false);
  const Eigen::Vector2d from = along_x ? Eigen::Vector2d(0.30, 0.0) : Eigen::Vector2d(0.5, -0.2);
  const Eigen::Vector2d to = along_x ? Eigen::Vector2d(0.70, 0.0) : Eigen::Vector2d(0.5, 0.2);
  const StrokeRun run = runFlatStroke(set_force_n, from, to);
  INFO("F_d " << set_force_n << " N: mean " << run.mean_n << " N, RMS error " << run.rms_error_n << " N over "
              << run.samples << " samples, max deviation " << run.max_deviation_m << " m");
  REQUIRE(run.completed);
  REQUIRE(run.samples > 1000);
  CHECK(run.rms_error_n < 0.15 * set_force_n);
  CHECK(std::abs(run.mean_n - set_force_n) < 0.03 * set_force_n);  // the integrator removes the offset
  // In the plane the pad lags its reference by the friction's static deflection plus the velocity lag;
  // nominal wiping must stay well inside the band that would make the tree call it a disturbance.
  CHECK(run.max_deviation_m > run.friction_lag_m);  // friction is real: the pad drags behind
  CHECK(run.max_deviation_m < 0.75 * RecoverySpec{}.deviation_threshold_m);
}
