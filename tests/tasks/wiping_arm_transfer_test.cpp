// Skill 1 on the 7-DoF arm (worlds/robots/arm7.json) from the stretched far end of the nominal sweep to a
// stroke start back and to the side, heading opposite the demonstration's (experiments/skills/transfer_arc.json
// goes +x+y, this transfer −x−y). The retreat before it ends within arrive_tolerance_m below hover height, so
// the transfer's start→goal direction rises by a few millimetres; with the minimal R_g (eq. 6-9) that small
// rise sets the axis of the half turn in the table plane, the arc is turned upside down and its set point
// runs 8 cm below the table (nominal_arm seed 7: the torque saturated as the table pushed back, the pad went
// 5 mm in). motion.upright_transfer turns the arc about the table normal instead.
#include <catch2/catch.hpp>

#include "common/json_file.hpp"
#include "dmp/skill_file.hpp"
#include "sim/physics_error.hpp"
#include "sim/world.hpp"
#include "tasks/wiping/wiping_controller.hpp"
#include "wiping_fixture.hpp"

namespace {

using namespace tasks::wiping;

struct TransferFigures {
  double min_pad_z_m = 1e9, max_pad_z_m = -1e9, arrival_error_m = 1e9;
  bool blew_up = false;
  SkillStatus status = SkillStatus::Running;
};

TransferFigures armReverseTransfer(bool upright) {
  common::Json arm = common::readJsonFile(wiping_test::sourcePath("worlds/robots/arm7.json"));
  arm.erase("kind");
  arm["urdf"] = wiping_test::sourcePath("worlds/robots/arm7.urdf");
  const sim::WorldSpec world_spec =
      sim::loadWorldSpec(wiping_test::sourcePath("worlds/tabletop.json"), {"parts.count=0", "robot=" + arm.dump()});
  sim::World world(world_spec, 1);
  const dmp::SkillSpec transfer = dmp::readSkillFile(wiping_test::sourcePath("experiments/skills/transfer_arc.json"));

  WipingSetup setup;
  setup.frame = SweepFrame::fromCleaning(CleaningSpec{});  // the nominal sweep, +x
  setup.skill1 = setup.skill2 = setup.skill3 = &transfer;
  setup.motion.upright_transfer = upright;
  setup.pad_yaw_rad = padYawFor(setup.frame, world);
  // Where a stroke's retreat leaves the pad: past the end line, 4 mm (the arrive tolerance) below hover height.
  const Eigen::Vector3d start_m(0.76, 0.0, setup.motion.hover_height_m - setup.motion.arrive_tolerance_m);
  const Eigen::Vector2d goal_xy_m(0.61, -0.15);
  Eigen::Isometry3d pad = Eigen::Isometry3d::Identity();
  pad.linear() = Eigen::AngleAxisd(setup.pad_yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  pad.translation() = start_m;
  world.resetFlange(pad * world.flangeToToolTip().inverse());

  WipingController controller(setup, world);
  TransferFigures run;
  try {
    for (int i = 0; i < 300; ++i) {  // hold until the arm has settled on its set point
      controller.step();
      world.step();
    }
    controller.startTransfer(goal_xy_m);
    for (int i = 0; i < 5000 && controller.moveStatus() == SkillStatus::Running; ++i) {
      controller.step();
      world.step();
      run.min_pad_z_m = std::min(run.min_pad_z_m, controller.padPosition_m().z());
      run.max_pad_z_m = std::max(run.max_pad_z_m, controller.padPosition_m().z());
    }
  } catch (const sim::PhysicsError&) {
    run.blew_up = true;  // the world's safety check: the pad went into the table
  }
  run.status = controller.moveStatus();
  const Eigen::Vector3d goal_m(goal_xy_m.x(), goal_xy_m.y(), setup.motion.hover_height_m);
  run.arrival_error_m = (controller.padPosition_m() - goal_m).norm();
  return run;
}

}  // namespace

TEST_CASE("on the arm a transfer heading opposite the demonstration's keeps the pad above the table",
          "[wiping][robot]") {
  const TransferFigures upright = armReverseTransfer(true);
  const TransferFigures minimal = armReverseTransfer(false);
  INFO("upright R_g: pad between " << upright.min_pad_z_m << " and " << upright.max_pad_z_m << " m, "
                                   << upright.arrival_error_m << " m from the goal at the end");
  INFO("minimal R_g: pad between " << minimal.min_pad_z_m << " and " << minimal.max_pad_z_m << " m, blew up "
                                   << minimal.blew_up);
  REQUIRE_FALSE(upright.blew_up);
  CHECK(upright.status == SkillStatus::Success);
  // The arc goes up (the demonstration's 15 cm, scaled), and the pad, which undershoots the goal's height as
  // it comes down (as after every transfer: 4 mm here, 7-9 mm in nominal_arm's runs), never touches the table.
  CHECK(upright.max_pad_z_m > 0.1);
  CHECK(upright.min_pad_z_m > 0.002);
  // The test can tell: the minimal rotation's arc drives the pad into the table.
  CHECK((minimal.blew_up || minimal.min_pad_z_m < 0.0));
}

