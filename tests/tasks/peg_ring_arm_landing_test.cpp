// Issue 28's landing on the arm, under the descent the task really runs (PegRingContext, the experiment's
// motion section): the peg lands 2 mm off the free ring's centre on its top face, guarded at 3 N and pressed
// at 6 N, with the datasheet sensor. experiments/peg_ring_arm.json turns on motion.contact_approach (a
// speed-limited move from the approach point to below the ring's nominal top, the press ramped in); with it
// off, the descent skill lands at its own speed and the arm's reflected mass makes the impact.
#include <algorithm>
#include <catch2/catch.hpp>

#include "support/paths.hpp"
#include "tasks/peg_ring/context.hpp"
#include "tasks/peg_ring/policy.hpp"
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

ArmLanding landArm(const std::vector<std::string>& sets, const Eigen::Vector2d& offset_m) {
  // The robot's unknown errors off, so the landing is at exactly `offset_m` from the true centre.
  std::vector<std::string> overrides = {"robot.repeatability_m=0", "robot.grasp_offset_m=0", "robot.grasp_tilt_rad=0"};
  overrides.insert(overrides.end(), sets.begin(), sets.end());
  const PegRingSpec spec = loadPegRingSpec(test_support::sourceDir() + "/experiments/peg_ring_arm.json", overrides);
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
  CHECK(centred.descent_s < 1.0);
}
