// The bounding policies: the calibrated no-learning torque rule and the ground-truth oracle.
#include <catch2/catch.hpp>
#include <Eigen/Geometry>
#include <cmath>

#include "tasks/peg_ring/spec.hpp"
#include "tasks/peg_ring/reference_policies.hpp"

using namespace tasks::peg_ring;

namespace {

// A contact wrench at peg offset e whose torque is the offset direction turned by `mount_rad` (any sensor
// mounting and sign convention): the rule must find that angle from the calibration alone.
Wrench rimWrench(const Eigen::Vector2d& e, double mount_rad) {
  const Eigen::Vector2d t = Eigen::Rotation2Dd(mount_rad) * e.normalized() * 0.08;
  Wrench w;
  w << -0.5 * e.normalized().x(), -0.5 * e.normalized().y(), -6.0, t.x(), t.y(), 0.0;
  return w;
}

}  // namespace

TEST_CASE("torque_direction steps its fixed distance towards the hole for any torque convention") {
  tasks::peg_ring::PolicySpec spec;
  spec.type = tasks::peg_ring::PolicyType::TorqueDirection;
  spec.torque_step_m = 0.0025;
  for (const double mount : {-M_PI / 2, 0.3, M_PI / 2, 2.9}) {
    INFO("mount " << mount);
    TorqueDirectionPolicy p(spec);
    std::vector<LabelledSample> cal;
    for (int k = 0; k < 8; ++k) {
      const Eigen::Vector2d e = 0.002 * Eigen::Vector2d(std::cos(k * M_PI / 4), std::sin(k * M_PI / 4));
      cal.push_back({rimWrench(e, mount), -e});
    }
    p.calibrate(cal);
    const Eigen::Vector2d start(0.5, 0.0);
    p.beginInsertion(start);
    for (const double a : {0.1, 1.7, 4.0}) {
      const Eigen::Vector2d e = 0.004 * Eigen::Vector2d(std::cos(a), std::sin(a));
      const Eigen::Vector2d step = p.nextPoint({start + e, rimWrench(e, mount)}, 1) - (start + e);
      CHECK(step.norm() == Approx(0.0025).epsilon(1e-12));
      CHECK(step.normalized().dot(-e.normalized()) == Approx(1.0).epsilon(1e-9));
    }
    // The rule does not learn.
    p.endInsertion({{start, rimWrench({0.001, 0}, mount)}, {start, Wrench::Zero()}}, true);
    CHECK(p.modelSamples() == 0);
  }
}

TEST_CASE("the oracle goes to the true centre and only it is given the truth") {
  Eigen::Vector2d centre(0.51, -0.02);
  tasks::peg_ring::PolicySpec spec;
  spec.type = tasks::peg_ring::PolicyType::Oracle;
  CHECK_THROWS_AS(makePolicy(spec, 1), std::logic_error);
  auto p = makePolicy(spec, 1, [&centre] { return centre; });
  CHECK(std::string(p->name()) == "oracle");
  p->beginInsertion({0.5, 0.0});
  CHECK(p->nextPoint({{0.5, 0.0}, Wrench::Zero()}, 1) == centre);
  centre = {0.49, 0.01};  // the ring was knocked: the oracle follows it
  CHECK(p->nextPoint({{0.5, 0.0}, Wrench::Zero()}, 2) == centre);
}
