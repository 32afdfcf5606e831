// The arms' contact physics (issue 28): the landing on the free ring, the stiffness a contact sees at the tool,
// and stability in long contact, for the operational-space law (the default) with the Jacobian-transpose law
// beside it where the difference is the point.
#include <algorithm>
#include <catch2/catch.hpp>

#include "arm_landing.hpp"
#include "sim_test_support.hpp"

namespace {

sim::WorldSpec onArm(const std::string& robot, const std::vector<std::string>& overrides = {}, bool shaping = true) {
  return sim_test::armWorldSpec("peg_ring.json", robot, shaping, sim_test::idealSensor(overrides));
}

Eigen::Vector3d rotateToWorld(const sim::World& world, const Eigen::Vector3d& sensor_frame) {
  return world.flangePose().linear() * sensor_frame;
}

}  // namespace

TEST_CASE(
    "landing 2 mm off on the free ring at the task's 6 N press, the arm neither drags the peg nor shoves the ring",
    "[sim][robot][landing]") {
  // The impact itself is the links' reflected mass meeting the ring (Λ_zz ≈ 8.6 kg against the flange's 1.2 kg):
  // no 1 kHz loop hides it (arm_controller.hpp), so at this 80 mm/s its force peak is not held to the flange's;
  // the task bounds it by its contact speed (motion.contact_approach, tests/tasks/peg_ring_arm_landing_test.cpp
  // holds the lateral peak to 2 N under the descent experiments/peg_ring_arm.json runs). What the
  // operational-space law removes is what follows: the coupled, heavy arm sliding the peg sideways over the rim
  // (the drag that pulled pegs in from 2.75 mm) and shoving the free ring.
  const sim_test::LandingFigures shaped = sim_test::landingFigures(onArm("cobot6"), 0.002);
  const sim_test::LandingFigures transpose = sim_test::landingFigures(onArm("cobot6", {}, false), 0.002);
  const sim_test::LandingFigures flange = sim_test::landingFigures(sim_test::pegRing(), 0.002);
  INFO("operational space: tip slid " << shaped.lateral_travel_m << " m, ring moved " << shaped.ring_shift_m
                                      << " m, lateral peak " << shaped.lateral_peak_n << " N");
  INFO("Jacobian transpose: tip slid " << transpose.lateral_travel_m << " m, ring moved " << transpose.ring_shift_m
                                       << " m, lateral peak " << transpose.lateral_peak_n << " N");
  INFO("flange: tip slid " << flange.lateral_travel_m << " m, ring moved " << flange.ring_shift_m << " m, lateral peak "
                           << flange.lateral_peak_n << " N");
  CHECK(shaped.normal_peak_n > 3.0);         // it did land
  CHECK(shaped.lateral_travel_m <= 0.3e-3);  // a third of the 1 mm radial clearance
  CHECK(shaped.ring_shift_m <= 0.1e-3);      // a few times the robot's 0.03 mm repeatability
  CHECK(shaped.lateral_peak_n < transpose.lateral_peak_n);
  // The test can tell: the Jacobian-transpose law drags and shoves beyond both bounds.
  CHECK(transpose.lateral_travel_m > 0.3e-3);
  CHECK(transpose.ring_shift_m > 0.1e-3);
  CHECK(shaped.inertia.topLeftCorner<3, 3>().trace() > 3.0 * flange.inertia.topLeftCorner<3, 3>().trace());
}

TEST_CASE("the stiffness a contact sees at the arm's tool is the commanded one within 10 percent per axis",
          "[sim][robot][stiffness]") {
  for (const std::string robot : {"cobot6", "arm7"}) {
    for (int axis = 0; axis < 3; ++axis) {
      sim::World world(onArm(robot, {"ring.clamped=true"}), 1);
      // The peg hangs in the clamped ring's hole, 3 mm above the table: 1 mm of clearance to the wall.
      const Eigen::Isometry3d ring = world.groundTruth().pose("ring");
      Eigen::Isometry3d flange = Eigen::Isometry3d::Identity();
      flange.translation() =
          Eigen::Vector3d(ring.translation().x(), ring.translation().y(), world.spec().table.top_z_m + 0.003) -
          world.flangeToToolTip().translation();
      world.resetFlange(flange);
      Eigen::Isometry3d target = flange;
      target.translation()[axis] += axis == 2 ? -0.005 : 0.003;  // 2 mm into the table or the wall
      world.commandFlangePose(target);
      sim_test::run(world, 1.0);
      Eigen::Vector3d force = Eigen::Vector3d::Zero(), error = Eigen::Vector3d::Zero();
      const int samples = 200;
      for (int i = 0; i < samples; ++i) {
        world.step();
        force += rotateToWorld(world, world.trueSensorWrench().head<3>());
        error += target.translation() - world.flangePose().translation();
      }
      force /= samples;
      error /= samples;
      // The contact holds the tool off the set point: K e = −(the wrench the tool puts on the flange).
      const double seen = -force[axis] / error[axis], commanded = world.spec().impedance.stiffness_n_per_m[axis];
      INFO(robot << " axis " << axis << ": force " << force.transpose() << " N, error " << error.transpose()
                 << " m, stiffness seen " << seen << " N/m");
      CHECK(std::abs(force[axis]) > 5.0);
      CHECK(seen == Approx(commanded).epsilon(0.10));
    }
  }
}

TEST_CASE("the tilt stiffness a contact sees at the arm's tool is the commanded one within 10 percent (rx, ry)",
          "[sim][robot][stiffness]") {
  // The tool's torque goes through the wrist sensor, which is what the law shapes (a load on the links above it
  // would meet the arm's own inertia ratio instead). The set point turns the peg 30 mrad about a horizontal axis
  // through the flange, and its tip, 77 mm below, meets the clamped ring's wall past the 1 mm clearance. Not rz:
  // no contact here holds a twist (a flat face on the table is one analytic patch without torsional friction,
  // the peg is round, and a box's side rolling on the ring's wall gave under 0.03 N m for 5 mrad).
  for (const std::string robot : {"cobot6", "arm7"}) {
    for (int axis = 0; axis < 2; ++axis) {
      sim::World world(onArm(robot, {"ring.clamped=true"}), 1);
      const Eigen::Vector3d ring = world.groundTruth().pose("ring").translation();
      Eigen::Isometry3d flange = Eigen::Isometry3d::Identity();
      flange.translation() =
          Eigen::Vector3d(ring.x(), ring.y(), world.spec().table.top_z_m + 0.003) - world.flangeToToolTip().translation();
      world.resetFlange(flange);
      Eigen::Isometry3d target = flange;
      target.linear() = Eigen::AngleAxisd(0.03, Eigen::Vector3d::Unit(axis)).toRotationMatrix() * flange.linear();
      world.commandFlangePose(target);
      sim_test::run(world, 1.0);
      Eigen::Vector3d torque = Eigen::Vector3d::Zero(), error = Eigen::Vector3d::Zero();
      const int samples = 200;
      for (int i = 0; i < samples; ++i) {
        world.step();
        torque += rotateToWorld(world, world.trueSensorWrench().tail<3>());
        // The controller's rotation error: the axis-angle of target * pose^T, world axes.
        const Eigen::AngleAxisd e(target.linear() * world.flangePose().linear().transpose());
        error += e.angle() * e.axis();
      }
      torque /= samples;
      error /= samples;
      // The contact holds the tool off the set point: K_rot e = -(the torque the tool puts on the flange).
      const double seen = -torque[axis] / error[axis], commanded = world.spec().impedance.stiffness_nm_per_rad[axis];
      INFO(robot << " rotation axis " << axis << ": torque " << torque.transpose() << " N m, error " << error.transpose()
                 << " rad, stiffness seen " << seen << " N m/rad");
      CHECK(std::abs(torque[axis]) > 0.1);
      CHECK(seen == Approx(commanded).epsilon(0.10));
    }
  }
}

TEST_CASE("ten seconds of contact at the 1 ms step: the arms' joint speeds do not grow", "[sim][robot][stability]") {
  for (const std::string robot : {"cobot6", "arm7"}) {
    for (const bool shaping : {true, false}) {
      // Pressed 6 N onto the ring's top face, 27 mm off the axis, by a set point below the contact.
      sim::World world(onArm(robot, {}, shaping), 1);
      const Eigen::Isometry3d ring = world.groundTruth().pose("ring");
      Eigen::Isometry3d flange = Eigen::Isometry3d::Identity();
      flange.translation() =
          ring.translation() + Eigen::Vector3d(0.027, 0, 0.001) - world.flangeToToolTip().translation();
      world.resetFlange(flange);
      Eigen::Isometry3d target = flange;
      target.translation().z() -= 0.001 + 6.0 / world.spec().impedance.stiffness_n_per_m.z();
      world.commandFlangePose(target);
      double early = 0, late = 0;
      bool always_in_contact = true;
      const int steps = 10000;
      Eigen::VectorXd q_before = world.jointPositions();
      for (int i = 0; i < steps; ++i) {
        world.step();
        if (i >= 500) always_in_contact = always_in_contact && world.toolInContact();
        const Eigen::VectorXd q = world.jointPositions();
        const double qd = (q - q_before).cwiseAbs().maxCoeff() / world.spec().dt_s;  // rad/s, the fastest joint
        q_before = q;
        if (i >= 1000 && i < 2000) early = std::max(early, qd);
        if (i >= steps - 1000) late = std::max(late, qd);
      }
      INFO(robot << (shaping ? " operational space" : " Jacobian transpose") << ": fastest joint over 1-2 s " << early
                 << ", over 9-10 s " << late);
      CHECK(always_in_contact);
      CHECK(late <= std::max(early, 1e-5));
      CHECK(late < 1e-3);
      CHECK(world.trueSensorWrench().z() == Approx(6.0).margin(0.5));
    }
  }
}
