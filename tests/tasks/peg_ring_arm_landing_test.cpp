// Issue 28's landing on the arm, under the descent the task really runs (PegRingContext, the experiment's
// motion section): the peg lands 2 mm off the free ring's centre on its top face, guarded at 3 N and pressed
// at 6 N, with the datasheet sensor. experiments/peg_ring_arm.json turns on motion.contact_approach (a
// speed-limited move from the approach point to below the ring's nominal top, the press ramped in); with it
// off, the descent skill lands at its own speed and the arm's reflected mass makes the impact.
#include <Eigen/Dense>
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <sstream>

#include "common/random.hpp"
#include "support/paths.hpp"
#include "tasks/peg_ring/context.hpp"
#include "tasks/peg_ring/policy.hpp"
#include "tasks/peg_ring/sensing.hpp"
#include "tasks/peg_ring/spec.hpp"

using namespace tasks::peg_ring;

namespace {

struct ArmLanding {
  double lateral_peak_n = 0;  ///< max |(f_x, f_y)| of the true sensor wrench over the descent and its settle
  double normal_peak_n = 0;
  double contact_speed_m_per_s = 0;  ///< the tip's downward speed at the first tool contact
  double ring_shift_m = 0;
  double tip_slide_m = 0;  ///< the tip's largest xy travel after the first contact
  bool contact = false;    ///< the descent concluded in contact
  double descent_s = 0;    ///< simulated time from the descent's start to its decision
  sim::Wrench decision = sim::Wrench::Zero();  ///< the decision wrench, as the robot reads it
};

ArmLanding landArm(const std::vector<std::string>& sets, const Eigen::Vector2d& offset_m,
                   const std::string& experiment = "peg_ring_arm.json") {
  // The robot's unknown errors off, so the landing is at exactly `offset_m` from the true centre.
  std::vector<std::string> overrides = {"robot.repeatability_m=0", "robot.grasp_offset_m=0", "robot.grasp_tilt_rad=0"};
  overrides.insert(overrides.end(), sets.begin(), sets.end());
  const PegRingSpec spec = loadPegRingSpec(test_support::sourceDir() + "/experiments/" + experiment, overrides);
  auto policy = makePolicy(spec.policy, 1);
  PegRingContext ctx(spec, spec.world, spec.skills, *policy);
  ctx.setWorld(std::make_unique<sim::World>(spec.world, 1001));
  sim::World& world = ctx.world();
  const Eigen::Vector2d ring0 = world.groundTruth().pose("ring").translation().head<2>();
  ctx.beginTrial(nullptr, 5);
  ctx.resetAbove(ring0 + offset_m);
  ctx.setTarget(ring0 + offset_m);
  const double t0 = ctx.now();
  ctx.startDescent();
  ArmLanding out;
  bool touched = false;
  Eigen::Vector2d tip_at_contact = Eigen::Vector2d::Zero();
  double tip_z_before = world.toolTipPose().translation().z();
  DescentState state = DescentState::Running;
  constexpr int kStepsPerTick = 10;  // the task's 100 Hz tree on the 1 ms physics step
  while ((state = ctx.updateDescent()) == DescentState::Running) {
    for (int s = 0; s < kStepsPerTick; ++s) {
      ctx.physicsStep();
      const Eigen::Vector3d tip = world.toolTipPose().translation();
      if (!touched && world.toolInContact()) {
        touched = true;
        tip_at_contact = tip.head<2>();
        out.contact_speed_m_per_s = (tip_z_before - tip.z()) / world.spec().dt_s;
      }
      tip_z_before = tip.z();
      const sim::Wrench w = world.trueSensorWrench();
      out.lateral_peak_n = std::max(out.lateral_peak_n, w.head<2>().norm());
      out.normal_peak_n = std::max(out.normal_peak_n, std::abs(w.z()));
      if (touched) out.tip_slide_m = std::max(out.tip_slide_m, (tip.head<2>() - tip_at_contact).norm());
    }
  }
  out.contact = state == DescentState::ConcludedContact;
  out.descent_s = ctx.now() - t0;
  out.decision = ctx.decisionWrench();
  out.ring_shift_m = (world.groundTruth().pose("ring").translation().head<2>() - ring0).norm();
  return out;
}

/// What the decision wrenches of landings on the ring's top tell of the offset (the method of
/// tests/sim/wrench_information_test.cpp): the centre of pressure (torque at the end face over f_z, tool length
/// only), a cubic least-squares fit of the offset's distance on its distance from the axis (first half of the
/// landings fitted, second half predicted), and its direction against the offset's.
struct LandingInformation {
  double distance_rmse_m = 0, mean_predictor_m = 0;  ///< held-out RMSE of the fit and of predicting the mean
  double max_direction_error_deg = 0;
};

LandingInformation landingInformation(const std::string& experiment, const std::vector<std::string>& sets) {
  constexpr int kLandings = 40;
  constexpr double kPi = 3.14159265358979323846;
  common::Random rng(1001);  // a development stream: the offsets, 1.4-5 mm (the peg's rim on the ring's top)
  std::vector<double> distance, cop_distance;
  LandingInformation out;
  for (int k = 0; k < kLandings; ++k) {
    const double r = rng.uniform(0.0014, 0.005), a = rng.uniform(0.0, 2 * kPi);
    const sim::Wrench w = landArm(sets, Eigen::Vector2d(r * std::cos(a), r * std::sin(a)), experiment).decision;
    const double face_z = -0.08;  // the peg's end face in the sensor frame (worlds/peg_ring.json's tool)
    const Eigen::Vector2d cop((face_z * w.x() - w[4]) / w.z(), (w[3] + face_z * w.y()) / w.z());
    distance.push_back(r);
    cop_distance.push_back(cop.norm());
    const double e = std::remainder(std::atan2(cop.y(), cop.x()) - a, 2 * kPi);
    out.max_direction_error_deg = std::max(out.max_direction_error_deg, std::abs(e) * 180 / kPi);
  }
  const int n = kLandings / 2;
  const auto row = [&](int i) {
    const double x = cop_distance[static_cast<std::size_t>(i)] * 1e3;  // mm: a well-conditioned cubic
    return Eigen::RowVector4d(1, x, x * x, x * x * x);
  };
  Eigen::MatrixXd X(n, 4);
  Eigen::VectorXd y(n);
  for (int i = 0; i < n; ++i) {
    X.row(i) = row(i);
    y[i] = distance[static_cast<std::size_t>(i)];
  }
  const Eigen::Vector4d b = X.colPivHouseholderQr().solve(y);
  double fit = 0, mean = 0;
  for (int i = n; i < kLandings; ++i) {
    const double d = distance[static_cast<std::size_t>(i)];
    fit += std::pow(row(i).dot(b) - d, 2);
    mean += std::pow(y.mean() - d, 2);
  }
  out.distance_rmse_m = std::sqrt(fit / n);
  out.mean_predictor_m = std::sqrt(mean / n);
  return out;
}

}  // namespace

TEST_CASE("the arm lands 2 mm off at the task's 6 N press with a lateral peak of at most 2 N",
          "[peg_ring][arm][landing]") {
  const Eigen::Vector2d offset(0.002, 0.0);
  const ArmLanding now = landArm({}, offset);
  const ArmLanding skill = landArm({"motion.contact_approach.speed_m_per_s=0"}, offset);
  INFO("contact approach: lateral peak " << now.lateral_peak_n << " N, normal peak " << now.normal_peak_n
                                         << " N, contact at " << now.contact_speed_m_per_s << " m/s, ring moved "
                                         << now.ring_shift_m << " m, tip slid " << now.tip_slide_m << " m, decided after "
                                         << now.descent_s << " s");
  INFO("descent skill alone: lateral peak " << skill.lateral_peak_n << " N, normal peak " << skill.normal_peak_n
                                            << " N, contact at " << skill.contact_speed_m_per_s << " m/s, decided after "
                                            << skill.descent_s << " s");
  REQUIRE(now.contact);  // it landed on the top face and decided in contact
  CHECK(now.normal_peak_n > 3.0);
  CHECK(now.lateral_peak_n <= 2.0);
  CHECK(now.ring_shift_m <= 0.1e-3);  // a few times the robot's 0.03 mm repeatability
  CHECK(now.tip_slide_m <= 0.3e-3);   // a third of the 1 mm radial clearance
  // The test can tell: the descent skill alone lands several times harder than the bound.
  REQUIRE(skill.contact);
  CHECK(skill.lateral_peak_n > 2.0);
  CHECK(skill.contact_speed_m_per_s > 2.0 * now.contact_speed_m_per_s);
}

TEST_CASE("the contact approach does not slow a descent into the hole beyond its timeout", "[peg_ring][arm][landing]") {
  // Centred: nothing is touched until the table under the hole, so the skill finishes the descent.
  const ArmLanding centred = landArm({}, Eigen::Vector2d::Zero());
  INFO("decided after " << centred.descent_s << " s, lateral peak " << centred.lateral_peak_n << " N");
  CHECK(centred.contact);
  // The attempt's timeout is 2 s; the floor approach (contact_approach.above_floor_m) adds its last 2 mm and
  // more at 10 mm/s: measured 1.03 s.
  CHECK(centred.descent_s < 1.5);
}

TEST_CASE("the soft landing's wrench tells the offset nearly as the flange's does; the skill's landing on the arm does not",
          "[peg_ring][arm][landing]") {
  const LandingInformation flange = landingInformation("peg_ring.json", {});
  const LandingInformation soft = landingInformation("peg_ring_arm.json", {});
  const LandingInformation hard = landingInformation("peg_ring_arm.json", {"motion.contact_approach.speed_m_per_s=0"});
  std::ostringstream text;
  for (const auto& [name, l] : {std::pair{"flange", flange}, std::pair{"arm, contact approach", soft},
                                std::pair{"arm, descent skill", hard}})
    text << name << ": distance held-out RMSE " << l.distance_rmse_m << " m (the mean " << l.mean_predictor_m
         << " m), largest direction error " << l.max_direction_error_deg << " deg\n";
  INFO(text.str());
  CHECK(flange.distance_rmse_m < 0.5 * flange.mean_predictor_m);
  CHECK(soft.distance_rmse_m < 0.5 * soft.mean_predictor_m);
  CHECK(soft.max_direction_error_deg < 10.0);
  // The test can tell: the impact's wrench gives a worse distance than the mean and directions off by more.
  CHECK(hard.distance_rmse_m > hard.mean_predictor_m);
  CHECK(hard.max_direction_error_deg > 10.0);
}

namespace {

/// An in-hole landing `offset_m` from the true centre through the task's descent: the decision wrench and the
/// wrench the press settles to, the sensor's mean over 50 ms starting 0.5 s after the decision (the set point
/// held at the press). Robot errors off, datasheet sensor.
struct InHoleLanding {
  bool inserted_depth = false;  ///< the robot's own kinematics put the tip below the success depth
  bool contact = false;
  sim::Wrench decision = sim::Wrench::Zero(), settled = sim::Wrench::Zero();
  double distance_n = 0;  ///< |decision - settled| in the success test's metric
};

InHoleLanding landArmInHole(const std::vector<std::string>& sets, const Eigen::Vector2d& offset_m) {
  std::vector<std::string> overrides = {"robot.repeatability_m=0", "robot.grasp_offset_m=0", "robot.grasp_tilt_rad=0"};
  overrides.insert(overrides.end(), sets.begin(), sets.end());
  const PegRingSpec spec = loadPegRingSpec(test_support::sourceDir() + "/experiments/peg_ring_arm.json", overrides);
  auto policy = makePolicy(spec.policy, 1);
  PegRingContext ctx(spec, spec.world, spec.skills, *policy);
  ctx.setWorld(std::make_unique<sim::World>(spec.world, 1001));
  const Eigen::Vector2d xy = ctx.world().groundTruth().pose("ring").translation().head<2>() + offset_m;
  ctx.beginTrial(nullptr, 5);
  ctx.resetAbove(xy);
  ctx.setTarget(xy);
  ctx.startDescent();
  constexpr int kStepsPerTick = 10;
  DescentState state = DescentState::Running;
  while ((state = ctx.updateDescent()) == DescentState::Running)
    for (int s = 0; s < kStepsPerTick; ++s) ctx.physicsStep();
  InHoleLanding out;
  out.contact = state == DescentState::ConcludedContact;
  out.decision = ctx.decisionWrench();
  const double decided_s = ctx.now();
  int n = 0;
  while (ctx.now() < decided_s + 0.55) {
    ctx.physicsStep();
    if (ctx.now() >= decided_s + 0.5) {
      out.settled += ctx.world().sensorWrench();
      ++n;
    }
  }
  out.settled /= std::max(n, 1);
  out.inserted_depth = ctx.measuredTip().z() < ctx.ringTopZ() - spec.sensing.success_depth_m;
  out.distance_n = wrenchDistance(out.decision, out.settled, spec.sensing);
  return out;
}

}  // namespace

TEST_CASE("on the arm the in-hole decision reads the settled press: landed at the approach's speed on the floor",
          "[peg_ring][arm][landing]") {
  // The arm's in-hole landing at the skill's speed (0.1 m/s on 8.6 kg) leaves a lateral transient that the peg,
  // held by friction on the floor, takes > 0.5 s to creep out of; through the 80 mm lever from the sensor to
  // the tip it moves the torque by 2-3 N in the success test's metric (h2 = 2 N), so inserted pegs were
  // judged out. With contact_approach.above_floor_m the floor is met at the approach's 10 mm/s.
  const double h2 = 2.0;
  for (const Eigen::Vector2d& offset : {Eigen::Vector2d(0, 0), Eigen::Vector2d(0.0006, 0), Eigen::Vector2d(0, -0.0006)}) {
    const InHoleLanding now = landArmInHole({}, offset);
    const InHoleLanding skill = landArmInHole({"motion.contact_approach.above_floor_m=0"}, offset);
    INFO("offset " << offset.transpose() << ": decision to settled " << now.distance_n << " N (floor approach), "
                   << skill.distance_n << " N (skill to the floor)");
    REQUIRE(now.contact);
    REQUIRE(now.inserted_depth);
    CHECK(now.distance_n < 0.5 * h2);  // measured 0.57 N: a slow creep of the held peg remains
    // The test can tell: the skill's landing decides on a wrench a success threshold away from its own rest.
    REQUIRE(skill.contact);
    CHECK(skill.distance_n > h2);  // measured 2.81 N
  }
}
