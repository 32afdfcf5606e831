// Skill 1 on the 7-DoF arm (worlds/robots/arm7.json) from the stretched far end of the nominal sweep to a
// stroke start back and to the side, heading opposite the demonstration's (experiments/skills/transfer_arc.json
// goes +x+y, this transfer −x−y). The retreat before it ends within arrive_tolerance_m below hover height, so
// the transfer's start→goal direction rises by a few millimetres; with the minimal R_g (eq. 6-9) that small
// rise sets the axis of the half turn in the table plane, the arc is turned upside down and its set point
// runs 8 cm below the table (nominal_arm seed 7: the torque saturated as the table pushed back, the pad went
// 5 mm in). motion.upright_transfer turns the arc about the table normal instead.
#include <catch2/catch.hpp>
#include <cmath>
#include <optional>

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
  double peak_speed_m_per_s = 0, handover_speed_m_per_s = -1;
  double landing_rms_n = 0;     ///< force RMS error over the stroke's first second after contact and settle
  double landing_max_z_m = -1;  ///< highest pad in that second (a bounce off the table)
  bool blew_up = false;
  SkillStatus status = SkillStatus::Running;
};

// The pad held at `start_m`, then skill 1 to `goal_xy_m` at hover height; with `stroke_to_xy_m`, skill 3 from the
// goal as soon as skill 1 reports arrival (as the tree does).
TransferFigures armTransfer(const Eigen::Vector3d& start_m, const Eigen::Vector2d& goal_xy_m, const tasks::wiping::MotionSpec& motion,
                            const std::optional<Eigen::Vector2d>& stroke_to_xy_m = std::nullopt) {
  common::Json arm = common::readJsonFile(wiping_test::sourcePath("worlds/robots/arm7.json"));
  arm.erase("kind");
  arm["urdf"] = wiping_test::sourcePath("worlds/robots/arm7.urdf");
  const sim::WorldSpec world_spec =
      sim::loadWorldSpec(wiping_test::sourcePath("worlds/tabletop.json"), {"parts.count=0", "robot=" + arm.dump()});
  sim::World world(world_spec, 1);
  const dmp::SkillSpec transfer = dmp::readSkillFile(wiping_test::sourcePath("experiments/skills/transfer_arc.json"));
  const dmp::SkillSpec stroke = dmp::readSkillFile(wiping_test::sourcePath("experiments/skills/wipe_stroke.json"));

  WipingSetup setup;
  setup.frame = SweepFrame::fromCleaning(CleaningSpec{});  // the nominal sweep, +x
  setup.skill1 = setup.skill2 = &transfer;
  setup.skill3 = &stroke;
  setup.motion = motion;
  setup.pad_yaw_rad = padYawFor(setup.frame, world);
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
      run.peak_speed_m_per_s = std::max(run.peak_speed_m_per_s, controller.padSpeed_m_per_s());
    }
    run.status = controller.moveStatus();
    run.handover_speed_m_per_s = controller.padSpeed_m_per_s();
    const Eigen::Vector3d goal_m(goal_xy_m.x(), goal_xy_m.y(), setup.motion.hover_height_m);
    run.arrival_error_m = (controller.padPosition_m() - goal_m).norm();
    if (stroke_to_xy_m && run.status == SkillStatus::Success) {
      controller.startStroke(goal_xy_m, *stroke_to_xy_m);
      double contact_s = -1, sq = 0;
      long long samples = 0;
      const double settle_s = setup.force.settle_s;
      for (int i = 0; i < 5000 && (contact_s < 0 || world.time_s() - contact_s < settle_s + 1.0); ++i) {
        controller.step();
        world.step();
        if (controller.strokePressing() && contact_s < 0) contact_s = world.time_s();
        if (contact_s < 0 || world.time_s() - contact_s < settle_s) continue;
        const double error_n = controller.trueNormalForce_n() - setup.force.contact_force_n;
        sq += error_n * error_n;
        ++samples;
        run.landing_max_z_m = std::max(run.landing_max_z_m, controller.padPosition_m().z());
      }
      run.landing_rms_n = std::sqrt(sq / static_cast<double>(std::max(1LL, samples)));
    }
  } catch (const sim::PhysicsError&) {
    run.blew_up = true;  // the world's safety check: the pad went into the table
  }
  return run;
}

// Where a stroke's retreat leaves the pad: past the end line, 4 mm (the arrive tolerance) below hover height.
Eigen::Vector3d afterRetreat(double x_m, double y_m) {
  const tasks::wiping::MotionSpec m;
  return {x_m, y_m, m.hover_height_m - m.arrive_tolerance_m};
}

TransferFigures armReverseTransfer(bool upright) {
  tasks::wiping::MotionSpec motion;
  motion.upright_transfer = upright;
  return armTransfer(afterRetreat(0.76, 0.0), Eigen::Vector2d(0.61, -0.15), motion);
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


TEST_CASE("on the arm a stroke handed over at the approach's speed lands without the transfer's fall",
          "[wiping][robot]") {
  // A long transfer back from the end line (nominal_arm seed 2's fourth) whose arc comes down steeply at its end;
  // the stroke's approach starts from wherever the pad is when skill 1 reports arrival.
  tasks::wiping::MotionSpec motion;
  motion.upright_transfer = true;
  const Eigen::Vector3d start = afterRetreat(0.7564, 0.1324);
  const Eigen::Vector2d goal(0.3765, -0.0234), stroke_end(0.76, -0.0234);
  const TransferFigures at_position = armTransfer(start, goal, motion, stroke_end);
  motion.arrive_speed_m_per_s = motion.approach_speed_m_per_s;
  const TransferFigures settled = armTransfer(start, goal, motion, stroke_end);
  INFO("position only: handed over at " << at_position.handover_speed_m_per_s << " m/s, then " << at_position.landing_rms_n
                                        << " N RMS, pad up to " << at_position.landing_max_z_m << " m");
  INFO("and speed: handed over at " << settled.handover_speed_m_per_s << " m/s, then " << settled.landing_rms_n
                                    << " N RMS, pad up to " << settled.landing_max_z_m << " m");
  REQUIRE_FALSE(settled.blew_up);
  REQUIRE(settled.status == SkillStatus::Success);
  CHECK(settled.handover_speed_m_per_s <= motion.approach_speed_m_per_s);
  CHECK(settled.landing_rms_n < 0.3);
  CHECK(settled.landing_max_z_m < 0.002);  // no bounce off the table
  // The test can tell: on position alone skill 1 hands over a pad still coming down at more than twice the
  // approach's speed (0.12 m/s here; 0.46 m/s in nominal_arm seed 2, whose pad hit the table at 43 N, bounced
  // 11 mm and wiped at 1.5 N RMS: the arm's posture there came from four strokes, not from a reset).
  CHECK(at_position.handover_speed_m_per_s > 2.0 * motion.approach_speed_m_per_s);
}

TEST_CASE("on the arm a short transfer's arc keeps to the speed limit", "[wiping][robot]") {
  // 19 cm with the demonstration's arc doubled: on the chord's duration its DMP climbs and falls at about 1.3 m/s.
  tasks::wiping::MotionSpec motion;
  motion.upright_transfer = true;
  const Eigen::Vector3d start = afterRetreat(0.626, 0.2569);
  const Eigen::Vector2d goal(0.485, 0.1361);
  const TransferFigures free_speed = armTransfer(start, goal, motion);
  motion.transfer_max_speed_m_per_s = 0.5;  // the arm experiments' value
  const TransferFigures limited = armTransfer(start, goal, motion);
  INFO("no limit: peak pad speed " << free_speed.peak_speed_m_per_s << " m/s, lowest pad " << free_speed.min_pad_z_m
                                   << " m, blew up " << free_speed.blew_up);
  INFO("limit 0.5 m/s: peak pad speed " << limited.peak_speed_m_per_s << " m/s, lowest pad " << limited.min_pad_z_m
                                         << " m");
  REQUIRE_FALSE(limited.blew_up);
  CHECK(limited.status == SkillStatus::Success);
  CHECK(limited.peak_speed_m_per_s < 0.5 * 1.1);  // the arm follows the stretched DMP within 10 %
  CHECK(limited.min_pad_z_m > 0.002);
  CHECK(free_speed.peak_speed_m_per_s > 1.0);  // the test can tell
}
