// Eq. 6-13: the variants' forcing transforms (rotation, distance ratio, shape scaling) and fallbacks.
#include "dmp/forcing_transform.hpp"

#include <Eigen/LU>
#include <catch2/catch.hpp>

#include "common/random.hpp"

namespace {

Eigen::VectorXd randomUnit(common::Random& rng, int n) {
  Eigen::VectorXd v(n);
  for (int i = 0; i < n; ++i) v(i) = rng.normal();
  return v.normalized();
}

void requireProperRotation(const Eigen::MatrixXd& R) {
  const auto n = R.rows();
  REQUIRE((R.transpose() * R - Eigen::MatrixXd::Identity(n, n)).norm() < 1e-13);
  REQUIRE(R.determinant() == Approx(1.0).epsilon(1e-13));
}

}  // namespace

TEST_CASE("minimal rotation is proper and maps the demo direction onto the new one") {
  common::Random rng(3);
  for (int n : {2, 3, 5}) {
    for (int trial = 0; trial < 200; ++trial) {
      const Eigen::VectorXd from = randomUnit(rng, n);
      Eigen::VectorXd to = randomUnit(rng, n);
      if (trial % 10 == 0) to = -from;  // antiparallel: a pi turn
      if (trial % 10 == 1) to = from;   // parallel: identity
      const Eigen::MatrixXd R = dmp::minimalRotation(from, to);
      requireProperRotation(R);
      REQUIRE((R * from - to).norm() < 1e-13);
      // Minimal: vectors orthogonal to both are left alone.
      Eigen::VectorXd other = randomUnit(rng, n);
      if (trial % 10 != 0) {
        const Eigen::VectorXd w = (to - from.dot(to) * from).normalized();
        other -= other.dot(from) * from;
        if (trial % 10 != 1) other -= other.dot(w) * w;
        REQUIRE((R * other - other).norm() < 1e-12);
      }
    }
  }
}

TEST_CASE("antiparallel new direction gives a pi rotation") {
  const Eigen::Vector3d from(0.3, -0.4, 0.2);
  const Eigen::MatrixXd R = dmp::minimalRotation(from.normalized(), -from.normalized());
  requireProperRotation(R);
  CHECK(R.trace() == Approx(-1.0).margin(1e-13));  // 1 + 2 cos(pi)
}

TEST_CASE("the upright rotation maps the demo direction onto the new one and keeps world z up") {
  common::Random rng(11);
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::Vector3d from = randomUnit(rng, 3), to = randomUnit(rng, 3);
    const Eigen::Matrix3d R = dmp::uprightRotation(from, to);
    requireProperRotation(R);
    REQUIRE((R * from - to).norm() < 1e-13);
    // A turn about z, then a tilt about a horizontal axis: the tilt is at most the elevations' difference.
    const double tilt = std::abs(std::asin(to.z()) - std::asin(from.z()));
    REQUIRE((R * Eigen::Vector3d::UnitZ()).z() >= std::cos(tilt) - 1e-12);
  }
  // Horizontal directions: a turn about z, which is also the minimal rotation.
  const Eigen::Vector3d east(1, 0, 0), north_west = Eigen::Vector3d(-1, 1, 0).normalized();
  CHECK((dmp::uprightRotation(east, north_west) - Eigen::Matrix3d(dmp::minimalRotation(east, north_west))).norm() <
        1e-13);
  // Vertical: no heading, the minimal rotation.
  CHECK((dmp::uprightRotation(east, Eigen::Vector3d::UnitZ()) * east - Eigen::Vector3d::UnitZ()).norm() < 1e-13);
}

TEST_CASE("for nearly opposite headings the upright rotation turns an arc about z where the minimal one flips it") {
  // A transfer demonstrated towards +x+y, replayed towards −x−y rising 3.6 mm over 21 cm (wiping on the arm).
  const Eigen::Vector3d from = Eigen::Vector3d(0.199, 0.202, 0.001).normalized();
  const Eigen::Vector3d to = Eigen::Vector3d(-0.1501, -0.1507, 0.0036).normalized();
  const Eigen::Vector3d up_minimal = Eigen::Matrix3d(dmp::minimalRotation(from, to)) * Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d up_upright = dmp::uprightRotation(from, to) * Eigen::Vector3d::UnitZ();
  INFO("demo's up after the minimal rotation " << up_minimal.transpose() << ", after the upright one "
                                              << up_upright.transpose());
  CHECK(up_upright.z() > 0.999);
  CHECK(up_minimal.z() < 0.0);  // the test can tell: the minimal rotation's axis lies in the table plane
}

TEST_CASE("shape scaling L of b and c leaves the track direction alone and scales its perpendiculars") {
  common::Random rng(5);
  for (int trial = 0; trial < 100; ++trial) {
    Eigen::Vector3d n = randomUnit(rng, 3);
    if (trial == 0) n = Eigen::Vector3d::UnitZ();  // vertical track: height falls back to world x
    const double b = 0.5 + trial * 0.01, c = 2.0 - trial * 0.01;
    const Eigen::Matrix3d L = dmp::shapeScaling(n, b, c);
    const Eigen::Matrix3d R0 = dmp::trackFrame(n);
    requireProperRotation(R0);
    REQUIRE((L * n - n).norm() < 1e-13);
    REQUIRE((L * R0.row(1).transpose() - b * R0.row(1).transpose()).norm() < 1e-13);
    REQUIRE((L * R0.row(2).transpose() - c * R0.row(2).transpose()).norm() < 1e-13);
    // e_c is the perpendicular closest to world z: no other unit perpendicular has a larger z.
    if (trial > 0) {
      const double best = R0(2, 2);
      for (double a = 0; a < 2 * M_PI; a += 0.1) {
        const Eigen::Vector3d p = std::cos(a) * R0.row(1).transpose() + std::sin(a) * R0.row(2).transpose();
        REQUIRE(p.z() <= best + 1e-12);
      }
    }
  }
}

TEST_CASE("rotation variant transform is s_g R_g") {
  const Eigen::Vector3d x0d(0, 0, 0), gd(0.3, 0, 0), x0(1, 1, 0), g(1, 1.6, 0);
  const auto t = dmp::forcingTransform(dmp::Variant::rotation, x0d, gd, x0, g);
  CHECK(t.distance_ratio == Approx(2.0));
  CHECK((t.matrix * (gd - x0d) - (g - x0)).norm() < 1e-13);
  CHECK(t.warnings.empty());
}

TEST_CASE("start equal to goal falls back to identity with a warning") {
  const Eigen::Vector3d a(0.1, 0.2, 0.3), b(0.4, 0.2, 0.3);
  for (auto variant : {dmp::Variant::rotation, dmp::Variant::modified}) {
    const auto in_rollout = dmp::forcingTransform(variant, a, b, a, a);
    CHECK(in_rollout.matrix.isIdentity(0));
    CHECK(in_rollout.warnings.size() == 1);
    const auto in_demo = dmp::forcingTransform(variant, a, a, a, b);
    CHECK(in_demo.matrix.isIdentity(0));
    CHECK(in_demo.warnings.size() == 1);
  }
}

TEST_CASE("classic variant never divides by zero") {
  const Eigen::Vector3d x0d(0, 0, 0), gd(0.3, 0, 0);  // no y or z motion in the demo
  const auto t = dmp::forcingTransform(dmp::Variant::classic, x0d, gd, Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0.6, 0.2, 0));
  REQUIRE(t.matrix.allFinite());
  CHECK(t.matrix(0, 0) == Approx(2.0));
  CHECK(t.matrix(1, 1) == 1.0);  // documented fallback: the dimension keeps the demo's forcing
  CHECK(t.matrix(2, 2) == 1.0);
  const auto same = dmp::forcingTransform(dmp::Variant::classic, x0d, x0d, x0d, x0d);
  CHECK(same.matrix.isIdentity(0));
}

TEST_CASE("shape scale needs the modified variant and three dimensions") {
  const Eigen::Vector3d a(0, 0, 0), b(1, 0, 0);
  CHECK_THROWS_AS(dmp::forcingTransform(dmp::Variant::rotation, a, b, a, b, 1.0, 2.0), std::invalid_argument);
  const Eigen::Vector2d a2(0, 0), b2(1, 0);
  CHECK_THROWS_AS(dmp::forcingTransform(dmp::Variant::modified, a2, b2, a2, b2, 1.0, 2.0), std::invalid_argument);
  CHECK_THROWS_AS(dmp::forcingTransform(dmp::Variant::modified, a, b, a, b, std::nan(""), 1.0), std::invalid_argument);
  CHECK_THROWS_AS(dmp::forcingTransform(dmp::Variant::modified, a, b, a2, b2), std::invalid_argument);
}
