// The input maps of the learned peg-ring policies (policy.inputs): pure functions, tested by their properties.
#include "tasks/peg_ring/input_map.hpp"

#include <catch2/catch.hpp>

#include <Eigen/Geometry>
#include <cmath>

#include "common/random.hpp"
#include "tasks/peg_ring/spec.hpp"
#include "tasks/peg_ring/bls_policy.hpp"

using namespace tasks::peg_ring;

namespace {

const Eigen::Vector3d kTip(0, 0, -0.08);  // the committed peg: 80 mm below the sensor

Wrench randomWrench(common::Random& rng) {
  Wrench w;
  for (int i = 0; i < 3; ++i) w(i) = rng.uniform(-3, 3);
  w(2) = rng.uniform(2, 10);  // a contact pushing the tool up
  for (int i = 3; i < 6; ++i) w(i) = rng.uniform(-0.3, 0.3);
  return w;
}

Wrench rotatedAboutToolAxis(const Wrench& w, double angle) {
  const Eigen::Matrix3d R = Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  Wrench r;
  r << R * w.head<3>(), R * w.tail<3>();
  return r;
}

}  // namespace

TEST_CASE("input maps: names, dimensions") {
  for (const char* n : {"raw", "tool_frame", "contact_polar"}) CHECK(std::string(inputMapName(inputMapFromName(n))) == n);
  CHECK_THROWS_AS(inputMapFromName("polar"), std::invalid_argument);
  CHECK(inputDimension(InputMap::Raw) == 6);
  CHECK(inputDimension(InputMap::ToolFrame) == 6);
  CHECK(inputDimension(InputMap::ContactPolar) == 5);
  common::Random rng(3);
  const Wrench w = randomWrench(rng);
  for (auto m : {InputMap::Raw, InputMap::ToolFrame, InputMap::ContactPolar})
    CHECK(mapInputs(w, m, "per_newton", kTip).size() == inputDimension(m));
}

TEST_CASE("tool_frame: the torque about the tip equals a hand-computed tau - r x F") {
  Wrench w;
  w << 1, 2, 3, 0.1, 0.2, 0.3;
  // r = (0, 0, -0.08): r x F = (ry Fz - rz Fy, rz Fx - rx Fz, rx Fy - ry Fx) = (0.16, -0.08, 0).
  const Wrench tip = toolFrameWrench(w, kTip);
  CHECK(tip.head<3>() == w.head<3>());
  CHECK(tip(3) == Approx(0.1 - 0.16).margin(1e-15));
  CHECK(tip(4) == Approx(0.2 + 0.08).margin(1e-15));
  CHECK(tip(5) == Approx(0.3).margin(1e-15));
  // An off-axis tip: r = (0.01, -0.02, -0.08), r x F = (-0.06 + 0.16, -0.08 - 0.03, 0.02 + 0.02).
  const Wrench tip2 = toolFrameWrench(w, {0.01, -0.02, -0.08});
  CHECK(tip2(3) == Approx(0.1 - 0.10).margin(1e-15));
  CHECK(tip2(4) == Approx(0.2 + 0.11).margin(1e-15));
  CHECK(tip2(5) == Approx(0.3 - 0.04).margin(1e-15));
  // The scaled map: F / 6 N, tau_tip / (6 N x 19 mm).
  const Eigen::VectorXd x = mapInputs(w, InputMap::ToolFrame, "per_newton", kTip);
  CHECK(x(0) == Approx(1.0 / kInputForceScaleN));
  CHECK(x(3) == Approx(-0.06 / (kInputForceScaleN * kInputLeverScaleM)));
}

TEST_CASE("contact_polar: a force at a point of the tip plane gives that point back as the centre of pressure") {
  common::Random rng(11);
  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector3d c(rng.uniform(-0.02, 0.02), rng.uniform(-0.02, 0.02), 0);  // contact, from the tip
    const Eigen::Vector3d f(rng.uniform(-3, 3), rng.uniform(-3, 3), rng.uniform(1, 10));
    Wrench sensor;
    sensor << f, (kTip + c).cross(f);  // what the sensor reads of that contact
    const Eigen::Vector2d cop = centreOfPressure(toolFrameWrench(sensor, kTip));
    CHECK((cop - c.head<2>()).norm() < 1e-12);
    const Eigen::VectorXd x = mapInputs(sensor, InputMap::ContactPolar, "per_newton", kTip);
    const double n = c.head<2>().norm();
    CHECK(x(2) == Approx((n - kLeverCentreM) / kLeverScaleM).margin(1e-9));
    CHECK((x.head<2>() - c.head<2>() / n).norm() < 1e-9);
    CHECK((x.tail<2>() - x(2) * x.head<2>()).norm() < 1e-12);
  }
}

TEST_CASE("input maps: rotating the wrench about the tool axis rotates the direction and keeps the magnitude") {
  common::Random rng(5);
  for (int i = 0; i < 200; ++i) {
    const Wrench w = randomWrench(rng);
    const double a = rng.uniform(-M_PI, M_PI);
    const Eigen::Matrix2d R2 = Eigen::Rotation2Dd(a).toRotationMatrix();
    const Wrench wr = rotatedAboutToolAxis(w, a);
    const Eigen::VectorXd p = mapInputs(w, InputMap::ContactPolar, "per_newton", kTip);
    const Eigen::VectorXd pr = mapInputs(wr, InputMap::ContactPolar, "per_newton", kTip);
    CHECK((pr.head<2>() - R2 * p.head<2>()).norm() < 1e-9);      // u rotates
    CHECK(pr(2) == Approx(p(2)).margin(1e-9));                  // m is kept
    CHECK((pr.tail<2>() - R2 * p.tail<2>()).norm() < 1e-9);      // m u rotates
    CHECK(p.head<2>().norm() == Approx(1.0));
    // tool_frame: the tip is on the tool axis, so force and torque about it rotate as vectors.
    const Eigen::VectorXd t = mapInputs(w, InputMap::ToolFrame, "per_newton", kTip);
    const Eigen::VectorXd tr = mapInputs(wr, InputMap::ToolFrame, "per_newton", kTip);
    const Eigen::Matrix3d R3 = Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    CHECK((tr.head<3>() - R3 * t.head<3>()).norm() < 1e-9);
    CHECK((tr.tail<3>() - R3 * t.tail<3>()).norm() < 1e-9);
  }
}

TEST_CASE("contact_polar is all zero without a normal force; raw is the paper's six components") {
  Wrench w;
  w << 0.2, 0.1, 0.3, 0.01, 0.02, 0;
  CHECK(mapInputs(w, InputMap::ContactPolar, "per_newton", kTip).isZero());
  w << 3, 4, 12, 0.1, 0.2, 0.3;  // |F| = 13
  CHECK(mapInputs(w, InputMap::Raw, "raw", kTip) == Eigen::VectorXd(w));
  CHECK((mapInputs(w, InputMap::Raw, "per_newton", kTip) - Eigen::VectorXd(w / 13.0)).norm() < 1e-15);
}

TEST_CASE("a bls policy with contact_polar learns a lever-to-offset map from relabelled calibrations") {
  // A synthetic rim contact: the centre of pressure sits 15-17 mm from the tip towards the offset direction
  // (turned by a fixed angle), its size growing with the offset; the label is the vector back to the hole.
  const auto wrenchAt = [](const Eigen::Vector2d& e) {
    const double r = e.norm();
    const Eigen::Vector2d d = Eigen::Rotation2Dd(0.4) * (e / r);
    const Eigen::Vector3d c(d.x() * (0.015 + 0.5 * (r - 0.001)), d.y() * (0.015 + 0.5 * (r - 0.001)), 0);
    const Eigen::Vector3d f(0, 0, 6);
    Wrench w;
    w << f, (kTip + c).cross(f);
    return w;
  };
  tasks::peg_ring::PolicySpec spec;
  spec.type = tasks::peg_ring::PolicyType::BlsFrozen;
  spec.inputs = "contact_polar";
  spec.bls.feature_windows = 4;
  spec.bls.nodes_per_window = 6;
  spec.bls.enhancement_nodes = 40;
  BlsPolicy p(spec, 2);
  std::vector<LabelledSample> samples;
  for (int k = 0; k < 16; ++k) {
    const double a = 2 * M_PI * k / 16, r = k % 2 ? 0.002 : 0.004;
    const Eigen::Vector2d e = r * Eigen::Vector2d(std::cos(a), std::sin(a));
    samples.push_back({wrenchAt(e), -e});
  }
  p.calibrate(samples);
  // The BLS's z-score is off for the fixed-scale maps.
  CHECK(p.model().normalizer().scale.isOnes());
  common::Random rng(8);
  double err = 0;
  for (int i = 0; i < 100; ++i) {
    const double r = rng.uniform(0.0015, 0.0045), a = rng.uniform(-M_PI, M_PI);
    const Eigen::Vector2d e = r * Eigen::Vector2d(std::cos(a), std::sin(a));
    err += (*p.predictCorrection(wrenchAt(e)) + e).norm() / 100;
  }
  CHECK(err < 0.0007);  // held out, inside the 1 mm capture radius on average
}
