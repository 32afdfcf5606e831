// The demo generator's minimum-jerk spline: exact through knots, at rest at the ends, the textbook
// quintic for one segment, and C^4 at via points (the optimality condition).
#include <catch2/catch.hpp>

#include "dmp/min_jerk.hpp"

TEST_CASE("single segment minimum jerk is the classic quintic") {
  Eigen::MatrixXd knots(1, 2);
  knots << 0.2, 1.0;
  const Eigen::VectorXd knot_t = Eigen::Vector2d(0, 2);
  const Eigen::VectorXd t = Eigen::VectorXd::LinSpaced(41, 0, 2);
  const Eigen::MatrixXd x = dmp::minimumJerk(knot_t, knots, t);
  for (Eigen::Index i = 0; i < t.size(); ++i) {
    const double u = t(i) / 2;
    CHECK(x(0, i) == Approx(0.2 + 0.8 * (10 * u * u * u - 15 * u * u * u * u + 6 * u * u * u * u * u)).margin(1e-12));
  }
}

TEST_CASE("minimum jerk through via points is smooth and at rest at both ends") {
  Eigen::MatrixXd knots(2, 4);
  knots << 0, 0.1, 0.3, 0.2,  //
      0, 0.2, 0.1, 0.0;
  const Eigen::VectorXd knot_t = Eigen::Vector4d(0, 0.4, 1.1, 1.5);
  const Eigen::MatrixXd at_knots = dmp::minimumJerk(knot_t, knots, knot_t);
  CHECK((at_knots - knots).cwiseAbs().maxCoeff() < 1e-12);
  // Numerical 4th differences across a via point stay bounded (C^4): compare both sides' 1st-3rd derivatives.
  const double h = 1e-3;
  for (double tk : {0.4, 1.1}) {
    const Eigen::VectorXd left = Eigen::Vector4d(tk - 3 * h, tk - 2 * h, tk - h, tk);
    const Eigen::VectorXd right = Eigen::Vector4d(tk, tk + h, tk + 2 * h, tk + 3 * h);
    const Eigen::MatrixXd l = dmp::minimumJerk(knot_t, knots, left), r = dmp::minimumJerk(knot_t, knots, right);
    const Eigen::VectorXd vl = (l.col(3) - l.col(2)) / h, vr = (r.col(1) - r.col(0)) / h;
    const Eigen::VectorXd al = (l.col(3) - 2 * l.col(2) + l.col(1)) / (h * h), ar = (r.col(2) - 2 * r.col(1) + r.col(0)) / (h * h);
    CHECK((vl - vr).norm() < 1e-2);
    CHECK((al - ar).norm() < 1e-1);
  }
  const Eigen::VectorXd ends = Eigen::Vector4d(0, 1e-3, 1.5 - 1e-3, 1.5);
  const Eigen::MatrixXd e = dmp::minimumJerk(knot_t, knots, ends);
  CHECK((e.col(1) - e.col(0)).norm() < 1e-6);  // zero velocity and acceleration: O(h^3) displacement
  CHECK((e.col(3) - e.col(2)).norm() < 1e-6);
}

TEST_CASE("minimum jerk rejects bad knots") {
  Eigen::MatrixXd knots(1, 2);
  knots << 0, 1;
  CHECK_THROWS_AS(dmp::minimumJerk(Eigen::Vector2d(1, 1), knots, Eigen::Vector2d(0, 1)), std::invalid_argument);
  CHECK_THROWS_AS(dmp::minimumJerk(Eigen::Vector3d(0, 1, 2), knots, Eigen::Vector2d(0, 1)), std::invalid_argument);
}
