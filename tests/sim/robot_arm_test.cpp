// The URDF arm (worlds/robots/cobot6.urdf on the peg-ring world): kinematics against the published
// DH table, the impedance controller's statics, joint limits, singularities, the wrist sensor, and
// determinism. Every check goes through the public World API.
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>

#include "common/random.hpp"

#include "arm_landing.hpp"
#include "sim_test_support.hpp"

namespace {

using sim_test::kPi;


sim::WorldSpec armWorld(std::vector<std::string> overrides = {}) {
  overrides.insert(overrides.begin(), "robot=robots/cobot6.json");
  return sim_test::pegRing(overrides);
}

// The UR5e's standard DH table as Universal Robots publishes it.
const sim_test::DhTable kUr5e = {{0, -0.425, -0.3922, 0, 0, 0}, {0.1625, 0, 0, 0.1333, 0.0997, 0.0996},
                                 {kPi / 2, 0, 0, kPi / 2, -kPi / 2, 0}};

std::vector<Eigen::Isometry3d> dhFrames(const Eigen::VectorXd& q) { return sim_test::dhFrames(kUr5e, q); }
Eigen::Isometry3d dhForwardKinematics(const Eigen::VectorXd& q) { return sim_test::dhFlangePose(kUr5e, q); }

double maxDrift(sim::World& world, double seconds, const Eigen::Vector3d& from) {
  double drift = 0;
  const auto steps = static_cast<long long>(seconds / world.spec().dt_s + 0.5);
  for (long long i = 0; i < steps; ++i) {
    world.step();
    drift = std::max(drift, (world.flangePose().translation() - from).norm());
  }
  return drift;
}

Eigen::Isometry3d at(double x, double y, double z) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() << x, y, z;
  return t;
}

}  // namespace

TEST_CASE("arm forward kinematics matches the DH table for 100 random configurations", "[sim][robot]") {
  sim::World world(armWorld(), 1);
  common::Random rng(7);
  double worst_m = 0, worst_rad = 0;
  for (int n = 0; n < 100; ++n) {
    Eigen::VectorXd q(6);
    for (int i = 0; i < 6; ++i) q[i] = rng.uniform(-kPi, kPi);
    world.resetJointPositions(q);
    REQUIRE(world.jointPositions().isApprox(q, 1e-12));
    const Eigen::Isometry3d expected = dhForwardKinematics(q), got = world.flangePose();
    worst_m = std::max(worst_m, (expected.translation() - got.translation()).norm());
    worst_rad = std::max(worst_rad, Eigen::AngleAxisd(expected.linear().transpose() * got.linear()).angle());
  }
  INFO("worst position error " << worst_m << " m, rotation " << worst_rad << " rad");
  CHECK(worst_m <= 1e-9);
  CHECK(worst_rad <= 1e-8);
}

TEST_CASE("the arm's link bodies are named by the URDF and posed at the DH frames", "[sim][robot][recording]") {
  sim::World world(armWorld(), 1);
  const std::vector<std::string> names = world.bodyNames();
  const std::vector<std::string> links{"link:base_link", "link:link1", "link:link2", "link:link3",
                                       "link:link4",     "link:link5", "link:link6", "link:flange"};
  REQUIRE(world.staticBodyCount() == 2);
  CHECK(names[1] == links[0]);  // the base never moves: among the static bodies
  CHECK(std::vector<std::string>(names.end() - 7, names.end()) == std::vector<std::string>(links.begin() + 1, links.end()));
  CHECK(std::find(names.begin(), names.end(), "flange") == names.end());  // no free flange body on an arm
  // Shapes from the URDF's collision elements: link2 is a 0.05 m cylinder of 0.3 m, turned onto x.
  const std::vector<sim::ShapePrimitive> upper_arm = world.linkShapes("link:link2");
  REQUIRE(upper_arm.size() == 1);
  CHECK(upper_arm[0].kind == sim::ShapePrimitive::Kind::cylinder);
  CHECK(upper_arm[0].radius_m == Approx(0.05));
  CHECK(upper_arm[0].length_m == Approx(0.3));
  CHECK(upper_arm[0].origin.translation().isApprox(Eigen::Vector3d(-0.2125, 0, 0.135)));
  CHECK(world.linkShapes("link:flange").empty());
  CHECK_THROWS_AS(world.linkShapes("tool"), std::invalid_argument);

  common::Random rng(11);
  std::vector<Eigen::Isometry3d> poses;
  double worst_m = 0, worst_rad = 0;
  for (int n = 0; n < 20; ++n) {
    Eigen::VectorXd q(6);
    for (int i = 0; i < 6; ++i) q[i] = rng.uniform(-kPi, kPi);
    world.resetJointPositions(q);
    world.bodyPoses(poses);
    REQUIRE(poses.size() == names.size());
    const std::vector<Eigen::Isometry3d> dh = dhFrames(q);
    // Link i's frame is DH frame i-1 turned by q_i about its z (the URDF's convention); the flange link is
    // DH frame 6 turned by pi about x.
    for (std::size_t l = 0; l < links.size(); ++l) {
      Eigen::Isometry3d expected = dh[std::min<std::size_t>(l == 0 ? 0 : l - 1, 6)];
      if (l >= 1 && l <= 6) expected.rotate(Eigen::AngleAxisd(q[static_cast<Eigen::Index>(l - 1)], Eigen::Vector3d::UnitZ()));
      if (l == 7) expected = dhForwardKinematics(q);
      const auto at = std::find(names.begin(), names.end(), links[l]) - names.begin();
      const Eigen::Isometry3d& got = poses[static_cast<std::size_t>(at)];
      worst_m = std::max(worst_m, (expected.translation() - got.translation()).norm());
      worst_rad = std::max(worst_rad, Eigen::AngleAxisd(expected.linear().transpose() * got.linear()).angle());
    }
  }
  INFO("worst link position error " << worst_m << " m, rotation " << worst_rad << " rad");
  CHECK(worst_m <= 1e-9);
  CHECK(worst_rad <= 1e-8);
}

TEST_CASE("arm gravity compensation holds the start pose within 0.1 mm for 5 s", "[sim][robot]") {
  sim::World world(armWorld(), 1);
  const Eigen::Vector3d start = world.flangePose().translation();
  CHECK(maxDrift(world, 5.0, start) <= 1e-4);

  // Without compensation the same arm sags: the test can tell.
  sim::World limp(armWorld({"impedance.gravity_compensation=false"}), 1);
  CHECK(maxDrift(limp, 0.5, start) > 1e-3);
}

TEST_CASE("a static push deflects the arm's flange by F/K within 5 percent in three poses", "[sim][robot]") {
  // A push on the flange link passes no sensor: the Jacobian-transpose law meets it with K, the
  // operational-space law with Λ Λ_d⁻¹ K (it shapes only what the wrist sensor reads; arm_physics_test
  // holds it to K for contacts at the tool).
  const Eigen::Vector3d stiffness(5000, 5000, 5000);
  const Eigen::Isometry3d poses[3] = {at(0.45, 0.15, 0.25), at(0.6, -0.1, 0.2), at(0.5, 0.0, 0.32)};
  const Eigen::Vector3d pushes[3] = {{20, 0, 0}, {0, -25, 0}, {0, 0, 30}};
  for (int k = 0; k < 3; ++k) {
    sim::World world(sim_test::armWorldSpec("peg_ring.json", "cobot6", false, sim_test::idealSensor({})), 1);
    world.resetFlange(poses[k]);
    sim_test::run(world, 0.3);
    const Eigen::Vector3d rest = world.flangePose().translation();
    sim::Disturbance push;
    push.start_s = world.time_s();
    push.duration_s = 10;
    push.force_n = pushes[k];
    world.addDisturbance(push);
    sim_test::run(world, 2.0);
    const Eigen::Vector3d deflection = world.flangePose().translation() - rest;
    const Eigen::Vector3d expected = pushes[k].cwiseQuotient(stiffness);
    INFO("pose " << k << " deflection " << deflection.transpose() << " expected " << expected.transpose());
    CHECK((deflection - expected).norm() <= 0.05 * expected.norm());
  }
}

TEST_CASE("a command through the arm's singularities neither blows up nor speeds off", "[sim][robot]") {
  // The Jacobian-transpose law; the operational-space law is not yet safe through the wrist singularity
  // (lib/sim/README.md).
  sim::World world(sim_test::armWorldSpec("peg_ring.json", "cobot6", false, sim_test::idealSensor({})), 1);
  // A set point moving at 0.2 m/s to far beyond reach: the arm stretches into the elbow singularity
  // and stays there.
  const Eigen::Vector3d from = world.flangePose().translation(), to(1.4, 0.0, 0.3);
  double top_speed = 0;
  for (int i = 0; i < 6000; ++i) {
    const double s = std::min(1.0, 0.2 * i * 1e-3 / (to - from).norm());
    world.commandFlangePose(at(from.x() + s * (to.x() - from.x()), s * to.y(), from.z() + s * (to.z() - from.z())));
    REQUIRE_NOTHROW(world.step());
    top_speed = std::max(top_speed, world.flangeTwist().head<3>().norm());
  }
  const double reach = (world.flangePose().translation() - Eigen::Vector3d(0, 0, 0.1625)).norm();
  CHECK(reach > 0.9);  // stretched out (upper arm + forearm + wrist: 0.96 m)
  CHECK(top_speed < 3.0);
  // Back, through the wrist singularity (joint 5 crosses 0 when the tool turns to horizontal).
  Eigen::Isometry3d back = at(0.5, 0.0, 0.3);
  back.linear() = Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  world.commandFlangePose(back);
  for (int i = 0; i < 4000; ++i) {
    REQUIRE_NOTHROW(world.step());
    top_speed = std::max(top_speed, world.flangeTwist().head<3>().norm());
  }
  CHECK(top_speed < 3.0);
  CHECK(world.jointPositions().allFinite());
}

TEST_CASE("the wrist sensor reads the tool's weight m g in the sensor frame, tared to zero", "[sim][robot][sensor]") {
  for (const double tilt : {0.0, 0.5}) {
    Eigen::Isometry3d pose = at(0.5, 0.05, 0.25);
    pose.linear() = Eigen::AngleAxisd(tilt, Eigen::Vector3d::UnitX()).toRotationMatrix();
    sim::World raw(armWorld({"sensor.tare=false"}), 1);
    raw.resetFlange(pose);
    sim_test::run(raw, 0.5);
    const double m = raw.spec().tool.mass_kg, length = raw.spec().tool.length_m;
    const Eigen::Matrix3d r = raw.flangePose().linear();
    const Eigen::Vector3d weight_sensor = r.transpose() * Eigen::Vector3d(0, 0, -9.81 * m);
    const Eigen::Vector3d torque_sensor = Eigen::Vector3d(0, 0, -0.5 * length).cross(weight_sensor);
    const sim::Wrench w = raw.sensorWrench();
    INFO("tilt " << tilt << " reads " << w.transpose());
    CHECK((w.head<3>() - weight_sensor).norm() <= 0.01 * m * 9.81);
    CHECK((w.tail<3>() - torque_sensor).norm() <= 0.01 * m * 9.81 * length);

    sim::World tared(armWorld(), 1);
    tared.resetFlange(pose);
    sim_test::run(tared, 0.5);
    CHECK(tared.sensorWrench().head<3>().norm() <= 0.01 * m * 9.81);
    CHECK(tared.sensorWrench().tail<3>().norm() <= 0.01 * m * 9.81 * length);
  }
}

TEST_CASE("the arm's wrist sensor reads a press on the ring", "[sim][robot][sensor]") {
  // A feed-forward press of 8 N on the ring's top face: the sensor carries it through the chain.
  sim::World world(armWorld({"impedance.stiffness_n_per_m=[5000,5000,0]"}), 1);
  const Eigen::Isometry3d ring = sim::nominalRingPose(world.spec());
  world.resetFlange(at(ring.translation().x() + 0.027, ring.translation().y(), ring.translation().z() + 0.081));
  sim::Wrench ff = sim::Wrench::Zero();
  ff[2] = -8.0;
  world.commandFeedforward(ff);
  sim_test::run(world, 1.0);
  CHECK(world.groundTruth().tool_in_contact);
  // The ring pushes back up on the tool; the joints' Coulomb friction (0.2 N·m at ~0.5 m, 0.05 N·m at
  // the wrist) may hold back a few tenths of a newton of the commanded press.
  CHECK(world.sensorWrench()[2] == Approx(8.0).margin(0.5));
  CHECK(world.sensorWrench()[2] < 8.0 + 1e-6);
}

TEST_CASE("arm trajectories are bit-identical for the same seed", "[sim][robot]") {
  auto trajectory = [](std::uint64_t seed) {
    sim::World world(armWorld({"sensor.force_noise_std_n=0.1"}), seed);
    std::vector<double> samples;
    for (int i = 0; i < 600; ++i) {
      world.commandFlangePose(at(0.5 + 0.05 * std::sin(0.01 * i), 0.02, 0.15 - 1e-4 * i));
      world.step();
      const Eigen::Matrix4d m = world.flangePose().matrix();
      samples.insert(samples.end(), m.data(), m.data() + 16);
      samples.push_back(world.sensorWrench()[2]);
    }
    return samples;
  };
  const auto a = trajectory(3), b = trajectory(3), c = trajectory(4);
  CHECK(a == b);
  CHECK(a != c);  // the seed reaches the sensor noise
}

TEST_CASE("the 7-DoF arm matches its modified DH table and holds the wiping start pose", "[sim][robot]") {
  // Franka's published modified (Craig) DH table for the Panda, typed here independently of the URDF.
  const double a[7] = {0, 0, 0, 0.0825, -0.0825, 0, 0.088};
  const double d[7] = {0.333, 0, 0.316, 0, 0.384, 0, 0};
  const double alpha[7] = {0, -kPi / 2, kPi / 2, kPi / 2, -kPi / 2, kPi / 2, kPi / 2};
  auto fk = [&](const Eigen::VectorXd& q) {
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    for (int i = 0; i < 7; ++i) {
      t.rotate(Eigen::AngleAxisd(alpha[i], Eigen::Vector3d::UnitX()));
      t.translate(Eigen::Vector3d(a[i], 0, 0));
      t.rotate(Eigen::AngleAxisd(q[i], Eigen::Vector3d::UnitZ()));
      t.translate(Eigen::Vector3d(0, 0, d[i]));
    }
    t.translate(Eigen::Vector3d(0, 0, 0.107));
    return t * Eigen::AngleAxisd(kPi, Eigen::Vector3d::UnitX());
  };
  const sim::WorldSpec spec = sim::loadWorldSpec(sim_test::worldPath("tabletop.json"), {"robot=robots/arm7.json"});
  sim::World world(spec, 1);
  REQUIRE(world.jointPositions().size() == 7);
  const Eigen::Vector3d start = world.flangePose().translation();
  CHECK(start.isApprox(spec.flange.start_position_m, 1e-9));
  CHECK(maxDrift(world, 2.0, start) <= 1e-4);

  common::Random rng(11);
  const double lower[7] = {-2.8973, -1.7628, -2.8973, -3.0718, -2.8973, -0.0175, -2.8973};
  const double upper[7] = {2.8973, 1.7628, 2.8973, -0.0698, 2.8973, 3.7525, 2.8973};
  double worst_m = 0;
  for (int n = 0; n < 100; ++n) {
    Eigen::VectorXd q(7);
    for (int i = 0; i < 7; ++i) q[i] = rng.uniform(lower[i], upper[i]);
    world.resetJointPositions(q);
    worst_m = std::max(worst_m, (fk(q).translation() - world.flangePose().translation()).norm());
  }
  CHECK(worst_m <= 1e-9);
}

TEST_CASE("a set-point step reaches the arm's joints latency_steps later", "[sim][robot]") {
  auto response = [](int latency, double rate_hz) {
    common::Json doc = sim_test::worldJson("peg_ring.json");
    common::Json robot = common::readJsonFile(sim_test::worldPath("robots/cobot6.json"));
    robot.erase("kind");
    robot["urdf"] = sim_test::worldPath("robots/cobot6.urdf");
    robot["latency_steps"] = latency;
    robot["controller_rate_hz"] = rate_hz;
    robot["inertia_shaping"] = false;  // the operational-space law needs a prompt 1 kHz loop (arm_controller.hpp)
    doc["robot"] = robot;
    sim::World world(sim::parseWorldSpec(doc, sim_test::worldPath("peg_ring.json")), 1);
    sim_test::run(world, 0.205);  // mid-period of a 100 Hz controller (its updates at 0.200 and 0.210 s)
    const double x0 = world.flangePose().translation().x();
    Eigen::Isometry3d target = world.commandedFlangePose();
    target.translation().x() += 0.01;
    world.commandFlangePose(target);
    std::vector<double> moved;
    for (int i = 0; i < 30; ++i) {
      world.step();
      moved.push_back(world.flangePose().translation().x() - x0);
    }
    return moved;
  };
  const auto now = response(0, 1000), late = response(10, 1000);
  CHECK(now[2] > 1e-7);
  CHECK(std::abs(late[9]) < 1e-8);  // the torques applied so far were measured before the step
  CHECK(late[14] > 1e-7);
  // A 100 Hz controller holds its torque for 10 steps: the step is first seen at its update at 0.210 s.
  const auto slow = response(0, 100);
  CHECK(std::abs(slow[3]) < 1e-8);
  CHECK(slow[8] > 1e-7);
}
