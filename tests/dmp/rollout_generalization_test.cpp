// The paper's claims (Fig. 1-3) as properties of rollouts: reproduction, exact similarity under the
// rotation variant, exact height scaling under the modified variant, and the distortions they avoid.
#include <Eigen/Geometry>
#include <catch2/catch.hpp>

#include "common/random.hpp"
#include "demo_factory.hpp"
#include "dmp/forcing_transform.hpp"
#include "dmp/rollout.hpp"

using dmp::Variant;

namespace {

dmp::Trajectory run(const dmp::SkillSpec& skill, const Eigen::Vector3d& start, const Eigen::Vector3d& goal,
                    double b = 1, double c = 1, bool run_on = false) {
  dmp::RolloutOptions options;
  options.start = start;
  options.goal = goal;
  options.scale_b = b;
  options.scale_c = c;
  options.run_on = run_on;
  return dmp::rolloutTrajectory(skill, options);
}

}  // namespace

TEST_CASE("each variant reproduces the demo with its own start and goal") {
  const dmp::Demo demo = dmp_test::minJerkDemo(dmp_test::arcKnots(), 1.0, 300);
  for (Variant v : {Variant::classic, Variant::rotation, Variant::modified}) {
    const dmp::SkillSpec& skill = dmp_test::arcSkill(v);
    dmp::RolloutOptions options;
    options.dt_s = 1e-3;
    const Eigen::MatrixXd x = dmp::sampleRollout(skill, options, demo.t_s);
    const double rmse = std::sqrt((x - demo.position).colwise().squaredNorm().mean());
    INFO(dmp::toString(v) << " rmse " << rmse);
    CHECK(rmse < 5e-4);  // 0.5 mm on a 30 cm arc with 30 basis functions
    CHECK(skill.fit.demos.at(0).rmse_m == Approx(rmse).epsilon(0.05));
  }
}

TEST_CASE("rotation variant rollout to a new goal is the similarity-transformed demo rollout") {
  const dmp::SkillSpec& skill = dmp_test::arcSkill(Variant::rotation);
  const dmp::Trajectory demo_rollout = run(skill, skill.demo_start, skill.demo_goal);
  common::Random rng(11);
  double classic_distortion = 0;
  for (int trial = 0; trial < 8; ++trial) {
    const Eigen::Vector3d start(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
    Eigen::Vector3d goal = start + 0.6 * Eigen::Vector3d(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
    if (trial == 0) goal = start - 1.7 * (skill.demo_goal - skill.demo_start);  // antiparallel
    const Eigen::Vector3d demo_delta = skill.demo_goal - skill.demo_start, delta = goal - start;
    const double s_g = delta.norm() / demo_delta.norm();
    const Eigen::MatrixXd R = dmp::minimalRotation(demo_delta.normalized(), delta.normalized());
    const dmp::Trajectory rotated = run(skill, start, goal);
    REQUIRE(rotated.t_s.size() == demo_rollout.t_s.size());
    const Eigen::MatrixXd expected = (s_g * R * (demo_rollout.position.colwise() - skill.demo_start)).colwise() + start;
    const double relative = (rotated.position - expected).cwiseAbs().maxCoeff() / delta.norm();
    INFO("trial " << trial << " relative deviation " << relative);
    REQUIRE(relative <= 1e-9);
    const dmp::Trajectory classic = run(dmp_test::arcSkill(Variant::classic), start, goal);
    classic_distortion = std::max(classic_distortion, (classic.position - expected).colwise().norm().maxCoeff() / delta.norm());
  }
  // The classic variant learns each axis separately: rotated goals distort its shape (paper Fig. 3, left).
  INFO("classic variant: worst deviation from the similar shape = " << classic_distortion << " of the track length");
  CHECK(classic_distortion > 0.1);
}

TEST_CASE("modified variant with L of 1 and c scales the height profile by exactly c") {
  const dmp::SkillSpec& skill = dmp_test::arcSkill(Variant::modified);
  const Eigen::Vector3d x0 = skill.demo_start, g = skill.demo_goal;
  const Eigen::Matrix3d R0 = dmp::trackFrame((g - x0).normalized());
  const dmp::Trajectory base = run(skill, x0, g);
  for (double c : {0.0, 0.5, 2.0, 3.0}) {
    const dmp::Trajectory scaled = run(skill, x0, g, 1.0, c);
    const Eigen::MatrixXd base_local = R0 * (base.position.colwise() - x0);
    const Eigen::MatrixXd scaled_local = R0 * (scaled.position.colwise() - x0);
    const double height = base_local.row(2).cwiseAbs().maxCoeff();
    INFO("c = " << c << ", demo height " << height);
    REQUIRE(height > 0.05);
    CHECK((scaled_local.row(2) - c * base_local.row(2)).cwiseAbs().maxCoeff() <= 1e-12 * height);
    CHECK((scaled_local.row(0) - base_local.row(0)).cwiseAbs().maxCoeff() <= 1e-12);  // along-track unchanged
    CHECK((scaled_local.row(1) - base_local.row(1)).cwiseAbs().maxCoeff() <= 1e-12);  // width unchanged
    const dmp::Trajectory converged = run(skill, x0, g, 1.0, c, true);
    CHECK((converged.position.rightCols(1) - g).norm() <= 1e-4);  // the goal is reached
  }
}

TEST_CASE("modified variant combines rotation and scaling in the new track frame") {
  const dmp::SkillSpec& skill = dmp_test::arcSkill(Variant::modified);
  const Eigen::Vector3d start(0.2, 0.4, 0.1), goal(0.0, 0.9, 0.35);  // rotated, rescaled, tilted
  const Eigen::Matrix3d R0 = dmp::trackFrame((goal - start).normalized());
  const dmp::Trajectory rotated = run(skill, start, goal);
  const dmp::Trajectory scaled = run(skill, start, goal, 0.5, 2.0);
  const Eigen::MatrixXd a = R0 * (rotated.position.colwise() - start), b = R0 * (scaled.position.colwise() - start);
  const double tol = 1e-12 * (goal - start).norm();
  CHECK((b.row(0) - a.row(0)).cwiseAbs().maxCoeff() <= tol);
  CHECK((b.row(1) - 0.5 * a.row(1)).cwiseAbs().maxCoeff() <= tol);
  CHECK((b.row(2) - 2.0 * a.row(2)).cwiseAbs().maxCoeff() <= tol);
}

TEST_CASE("scaling a world axis distorts a motion not perpendicular to it while the modified variant does not") {
  // Paper Fig. 1b: an arc whose start->goal line climbs; eq. 10-11's L = diag(1, 1, c) in world axes.
  Eigen::MatrixXd knots(3, 4);
  knots << 0.0, 0.05, 0.2, 0.3,  //
      0.0, 0.0, 0.0, 0.0,        //
      0.0, 0.12, 0.2, 0.2;
  dmp::FitOptions fit;
  fit.variant = Variant::modified;
  const dmp::SkillSpec skill = dmp::fitSkill({dmp_test::minJerkDemo(knots, 1.0, 300)}, fit);
  const Eigen::Vector3d x0 = skill.demo_start, g = skill.demo_goal;
  const Eigen::Matrix3d R0 = dmp::trackFrame((g - x0).normalized());
  const double c = 2.0;
  dmp::RolloutOptions options;
  const dmp::Trajectory base = dmp::rolloutTrajectory(skill, options);
  const dmp::Trajectory naive = dmp::rolloutTrajectory(skill, options, Eigen::Vector3d(1, 1, c).asDiagonal().toDenseMatrix());
  options.scale_c = c;
  const dmp::Trajectory modified = dmp::rolloutTrajectory(skill, options);
  const Eigen::MatrixXd base_local = R0 * (base.position.colwise() - x0);
  const double naive_track = ((R0 * (naive.position.colwise() - x0)).row(0) - base_local.row(0)).cwiseAbs().maxCoeff();
  const double modified_track = ((R0 * (modified.position.colwise() - x0)).row(0) - base_local.row(0)).cwiseAbs().maxCoeff();
  INFO("along-track distortion: world-axis scaling " << naive_track << " m, modified " << modified_track << " m");
  CHECK(naive_track > 0.01);
  CHECK(modified_track < 1e-12);
}
