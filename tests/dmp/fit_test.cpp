// Fitting: the three methods agree on clean data; the trajectory fit wins on noisy and coarse demos;
// several demos with different goals make one skill; the Huber loss resists outliers; bad input errors.
#include <catch2/catch.hpp>

#include "common/input_error.hpp"
#include "demo_factory.hpp"
#include "dmp/forcing_transform.hpp"
#include "dmp/rollout.hpp"

using dmp::FitMethod;

namespace {

dmp::SkillSpec fit(const std::vector<dmp::Demo>& demos, FitMethod method, int basis = 30, double huber = 0,
                   dmp::Variant variant = dmp::Variant::modified) {
  dmp::FitOptions options;
  options.method = method;
  options.basis_count = basis;
  options.huber_delta = huber;
  options.variant = variant;
  return dmp::fitSkill(demos, options);
}

double rmseAgainst(const dmp::SkillSpec& skill, const dmp::Demo& truth) {
  dmp::RolloutOptions options;
  const Eigen::MatrixXd x = dmp::sampleRollout(skill, options, truth.t_s);
  return std::sqrt((x - truth.position).colwise().squaredNorm().mean());
}

}  // namespace

TEST_CASE("fitting methods agree on clean data") {
  const dmp::Demo demo = dmp_test::minJerkDemo(dmp_test::arcKnots(), 1.0, 400);
  const dmp::SkillSpec lwr = fit({demo}, FitMethod::lwr, 50);
  const dmp::SkillSpec ceres = fit({demo}, FitMethod::ceres, 50);
  const dmp::SkillSpec trajectory = fit({demo}, FitMethod::ceres_trajectory, 50);
  dmp::RolloutOptions options;
  const auto a = dmp::rolloutTrajectory(lwr, options).position, b = dmp::rolloutTrajectory(ceres, options).position,
             c = dmp::rolloutTrajectory(trajectory, options).position;
  const double track = (demo.position.rightCols(1) - demo.position.leftCols(1)).norm();
  INFO("lwr " << lwr.fit.demos[0].rmse_m << " ceres " << ceres.fit.demos[0].rmse_m << " trajectory "
              << trajectory.fit.demos[0].rmse_m << " m rmse");
  CHECK((a - b).colwise().norm().maxCoeff() < 0.01 * track);
  CHECK((b - c).colwise().norm().maxCoeff() < 0.002 * track);
  for (const auto* s : {&lwr, &ceres, &trajectory}) CHECK(s->fit.demos[0].rmse_m < 0.005 * track);
  CHECK(ceres.fit.solver.termination == "CONVERGENCE");
  CHECK(trajectory.fit.solver.termination == "CONVERGENCE");
  CHECK(lwr.fit.solver.termination.empty());
}

TEST_CASE("lwr weights are the closed form of locally weighted regression") {
  // Reference (one demo, so M = I): w_l = sum_t psi_l(s_t) s_t f_t / sum_t psi_l(s_t) s_t^2 over every
  // sample, with f_t = tau^2 xdd - k (g - x) + d tau xd from the same smoothed demo, and the fit's
  // documented ridge of 1e-12 times the mass (it keeps unexcited dimensions at zero).
  const dmp::Demo demo = dmp_test::minJerkDemo(dmp_test::arcKnots(), 1.2, 500, 2e-4);
  const dmp::SkillSpec skill = fit({demo}, FitMethod::lwr, 40);
  const dmp::PreparedDemo p = dmp::prepareDemo(demo);
  const double tau = p.duration_s;
  Eigen::MatrixXd expected(3, 40);
  for (int l = 0; l < 40; ++l) {
    Eigen::Vector3d numerator = Eigen::Vector3d::Zero();
    double denominator = 0;
    for (Eigen::Index t = 0; t < p.t_s.size(); ++t) {
      const double s = std::exp(-skill.alpha * p.t_s(t) / tau);
      const double psi = std::exp(-skill.basis.widths(l) * std::pow(s - skill.basis.centers(l), 2));
      const Eigen::Vector3d f = tau * tau * p.acceleration.col(t) - skill.k * (p.goal - p.position.col(t)) +
                                skill.d * tau * p.velocity.col(t);
      numerator += psi * s * f;
      denominator += psi * s * s;
    }
    expected.col(l) = numerator / (denominator * (1 + 1e-12));
  }
  const double error = (skill.weights - expected).cwiseAbs().maxCoeff() / expected.cwiseAbs().maxCoeff();
  INFO("largest weight difference relative to the largest weight: " << error);
  CHECK(error < 1e-13);
}

TEST_CASE("ceres_trajectory has a lower position rmse than lwr on noisy demos") {
  const dmp::Demo clean = dmp_test::minJerkDemo(dmp_test::arcKnots(), 1.0, 300);
  const dmp::Demo noisy = dmp_test::minJerkDemo(dmp_test::arcKnots(), 1.0, 300, 1e-3, 42);
  const dmp::SkillSpec lwr = fit({noisy}, FitMethod::lwr), trajectory = fit({noisy}, FitMethod::ceres_trajectory);
  const double lwr_truth = rmseAgainst(lwr, clean), trajectory_truth = rmseAgainst(trajectory, clean);
  INFO("against the noisy samples: lwr " << lwr.fit.demos[0].rmse_m << ", trajectory " << trajectory.fit.demos[0].rmse_m
                                         << "; against the clean path: lwr " << lwr_truth << ", trajectory " << trajectory_truth);
  CHECK(trajectory.fit.demos[0].rmse_m < lwr.fit.demos[0].rmse_m);
  CHECK(trajectory_truth < lwr_truth);
}

TEST_CASE("ceres_trajectory has a lower position rmse than lwr on coarsely sampled demos") {
  const dmp::Demo coarse = dmp_test::minJerkDemo(dmp_test::arcKnots(), 1.0, 15);
  const dmp::Demo dense = dmp_test::minJerkDemo(dmp_test::arcKnots(), 1.0, 400);
  const dmp::SkillSpec lwr = fit({coarse}, FitMethod::lwr), trajectory = fit({coarse}, FitMethod::ceres_trajectory);
  INFO("at the samples: lwr " << lwr.fit.demos[0].rmse_m << ", trajectory " << trajectory.fit.demos[0].rmse_m
                              << "; between them: lwr " << rmseAgainst(lwr, dense) << ", trajectory " << rmseAgainst(trajectory, dense));
  CHECK(trajectory.fit.demos[0].rmse_m < 0.5 * lwr.fit.demos[0].rmse_m);
  CHECK(rmseAgainst(trajectory, dense) < rmseAgainst(lwr, dense));
}

TEST_CASE("several demos with different starts and goals make one rotation-invariant skill") {
  // Demo 2 is demo 1 under a similarity transform: one skill must reproduce both.
  const Eigen::MatrixXd knots = dmp_test::arcKnots();
  const Eigen::Vector3d delta = knots.col(knots.cols() - 1) - knots.col(0);
  const Eigen::Vector3d new_delta(0.1, 0.35, 0.05);
  const Eigen::MatrixXd R = dmp::minimalRotation(delta.normalized(), new_delta.normalized());
  const Eigen::MatrixXd knots2 = ((new_delta.norm() / delta.norm()) * R * knots).colwise() + Eigen::Vector3d(0.5, -0.2, 0.1);
  const std::vector<dmp::Demo> demos = {dmp_test::minJerkDemo(knots, 1.0, 300), dmp_test::minJerkDemo(knots2, 1.4, 300)};
  for (FitMethod method : {FitMethod::lwr, FitMethod::ceres, FitMethod::ceres_trajectory}) {
    const dmp::SkillSpec skill = fit(demos, method, 30, 0, dmp::Variant::rotation);
    REQUIRE(skill.fit.demos.size() == 2);
    INFO(dmp::toString(method) << ": " << skill.fit.demos[0].rmse_m << ", " << skill.fit.demos[1].rmse_m);
    CHECK(skill.tau_s == Approx(1.0));
    CHECK(skill.fit.demos[1].duration_s == Approx(1.4));
    CHECK(skill.fit.demos[0].rmse_m < 0.005);
    CHECK(skill.fit.demos[1].rmse_m < 0.005 * new_delta.norm() / delta.norm() + 1e-4);
  }
}

TEST_CASE("huber loss resists outliers in a demo") {
  const dmp::Demo clean = dmp_test::minJerkDemo(dmp_test::arcKnots(), 1.0, 300);
  dmp::Demo spiky = clean;
  for (Eigen::Index i = 7; i < spiky.t_s.size(); i += 23) spiky.position(2, i) += 0.02;  // 2 cm glitches
  // A short smoothing window keeps each glitch a few large forcing residuals (an outlier, not a bias).
  dmp::FitOptions options;
  options.smoothing.window_s = 4.0 / 299;
  const dmp::SkillSpec plain = dmp::fitSkill({spiky}, options);
  options.huber_delta = 0.3;
  const dmp::SkillSpec robust = dmp::fitSkill({spiky}, options);
  const double plain_truth = rmseAgainst(plain, clean), robust_truth = rmseAgainst(robust, clean);
  INFO("error against the clean path: least squares " << plain_truth << ", huber " << robust_truth);
  CHECK(robust.fit.huber_delta == 0.3);
  CHECK(robust.fit.solver.termination == "CONVERGENCE");
  CHECK(robust_truth < 0.5 * plain_truth);
}

TEST_CASE("fit rejects mismatched dimensions too few samples and too few basis functions") {
  const dmp::Demo a = dmp_test::minJerkDemo(dmp_test::arcKnots(), 1.0, 50);
  dmp::Demo b = dmp_test::minJerkDemo(dmp_test::arcKnots().topRows(2), 1.0, 50);
  b.source = "two.csv";
  CHECK_THROWS_WITH(fit({a, b}, FitMethod::lwr), Catch::Contains("two.csv") && Catch::Contains("differ"));
  CHECK_THROWS_WITH(fit({a}, FitMethod::lwr, 1), Catch::Contains("basis") && Catch::Contains("at least 2"));
  dmp::Demo tiny = a;
  tiny.t_s = tiny.t_s.head(2).eval();
  tiny.position = tiny.position.leftCols(2).eval();
  CHECK_THROWS_WITH(fit({tiny}, FitMethod::lwr), Catch::Contains("at least 3 samples"));
  CHECK_THROWS_AS(dmp::fitSkill({}, dmp::FitOptions{}), common::InputError);
}

TEST_CASE("a demo whose start equals its goal still fits") {
  Eigen::MatrixXd loop(3, 4);
  loop << 0.0, 0.1, 0.1, 0.0,  //
      0.0, 0.0, 0.1, 0.0,      //
      0.0, 0.05, 0.05, 0.0;
  const dmp::Demo demo = dmp_test::minJerkDemo(loop, 1.0, 200);
  for (dmp::Variant v : {dmp::Variant::classic, dmp::Variant::rotation, dmp::Variant::modified}) {
    const dmp::SkillSpec skill = fit({demo}, FitMethod::ceres, 30, 0, v);
    INFO(dmp::toString(v));
    REQUIRE(skill.weights.allFinite());
    CHECK(skill.fit.demos[0].rmse_m < 1e-3);
    // One warning for snapping the ends together, one for the R = I fallback (not needed by classic).
    CHECK(skill.fit.warnings.size() == (v == dmp::Variant::classic ? 1u : 2u));
    CHECK(skill.demo_goal == skill.demo_start);
  }
}
