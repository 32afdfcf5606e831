// Integration of the transformation system: stability limit, order of accuracy, temporal scaling,
// run-on, phase stopping, no allocation per step, and the rollout's input errors.
#include <catch2/catch.hpp>

#include "common/input_error.hpp"
#include "demo_factory.hpp"
#include "dmp/rollout.hpp"
#include "support/counting_new.hpp"  // the one file of test_dmp that includes it

using dmp::Integrator;
using dmp::Variant;

namespace {

double maxErrorAgainst(const dmp::SkillSpec& skill, Integrator integrator, double dt, const Eigen::MatrixXd& reference,
                       int reference_stride) {
  dmp::RolloutOptions options;
  options.integrator = integrator;
  options.dt_s = dt;
  const dmp::Trajectory t = dmp::rolloutTrajectory(skill, options);
  double err = 0;
  for (Eigen::Index i = 0; i < t.t_s.size(); ++i)
    err = std::max(err, (t.position.col(i) - reference.col(i * reference_stride)).norm());
  return err;
}

}  // namespace

TEST_CASE("the stability limit separates decaying from diverging steps") {
  const dmp::SkillSpec& skill = dmp_test::arcSkill(Variant::modified);
  for (Integrator integrator : {Integrator::rk4, Integrator::semi_implicit_euler}) {
    const double limit = dmp::maxStableStep_s(skill.k, skill.d, skill.tau_s, integrator);
    INFO(dmp::toString(integrator) << " limit " << limit << " s");
    REQUIRE(limit > 1e-3);
    for (double factor : {0.9, 1.1}) {
      dmp::RolloutOptions options;
      options.integrator = integrator;
      options.start = Eigen::Vector3d(1, 1, 1);  // far from the goal: the linear part dominates
      dmp::Rollout rollout(skill, options);
      for (int i = 0; i < 400; ++i) rollout.step(factor * limit);
      const double distance = (rollout.position() - rollout.goal()).norm();
      if (factor < 1) CHECK(distance < 1.0);
      else CHECK(distance > 1e3);
    }
    dmp::RolloutOptions too_big;
    too_big.integrator = integrator;
    too_big.dt_s = 1.01 * limit;
    CHECK_THROWS_AS(dmp::Rollout(skill, too_big), common::InputError);
  }
}

TEST_CASE("rk4 converges with fourth order and semi-implicit euler with first order") {
  const dmp::SkillSpec& skill = dmp_test::arcSkill(Variant::modified);
  dmp::RolloutOptions fine;
  fine.dt_s = 1.0 / 6400;
  const Eigen::MatrixXd reference = dmp::rolloutTrajectory(skill, fine).position;
  const double rk_coarse = maxErrorAgainst(skill, Integrator::rk4, 1.0 / 100, reference, 64);
  const double rk_fine = maxErrorAgainst(skill, Integrator::rk4, 1.0 / 200, reference, 32);
  const double eu_coarse = maxErrorAgainst(skill, Integrator::semi_implicit_euler, 1.0 / 400, reference, 16);
  const double eu_fine = maxErrorAgainst(skill, Integrator::semi_implicit_euler, 1.0 / 800, reference, 8);
  INFO("rk4 " << rk_coarse << " -> " << rk_fine << ", euler " << eu_coarse << " -> " << eu_fine);
  CHECK(rk_coarse / rk_fine == Approx(16).epsilon(0.25));
  CHECK(eu_coarse / eu_fine == Approx(2).epsilon(0.15));
}

TEST_CASE("temporal scaling by tau stretches the rollout in time only") {
  const dmp::SkillSpec& skill = dmp_test::arcSkill(Variant::modified);
  dmp::RolloutOptions a, b;
  a.dt_s = 1e-3;
  b.tau_s = 3 * skill.tau_s;
  b.dt_s = 3e-3;
  const dmp::Trajectory fast = dmp::rolloutTrajectory(skill, a), slow = dmp::rolloutTrajectory(skill, b);
  REQUIRE(fast.t_s.size() == slow.t_s.size());
  CHECK(slow.t_s(slow.t_s.size() - 1) == Approx(3 * skill.tau_s));
  CHECK((fast.position - slow.position).cwiseAbs().maxCoeff() < 1e-12);
  CHECK((fast.velocity - 3 * slow.velocity).cwiseAbs().maxCoeff() < 1e-10);
}

TEST_CASE("a rollout starts at the start and ends at tau unless run-on continues to convergence") {
  const dmp::SkillSpec& skill = dmp_test::arcSkill(Variant::modified);
  dmp::RolloutOptions options;
  options.dt_s = 0.0007;  // tau is not a multiple of dt: the last step is shortened
  const dmp::Trajectory t = dmp::rolloutTrajectory(skill, options);
  CHECK((t.position.col(0) - skill.demo_start).norm() == 0.0);
  CHECK(t.t_s(t.t_s.size() - 1) == Approx(skill.tau_s).epsilon(1e-12));
  options.run_on = true;
  options.convergence_tol_m = 1e-6;
  const dmp::Trajectory on = dmp::rolloutTrajectory(skill, options);
  CHECK(on.t_s(on.t_s.size() - 1) > skill.tau_s);
  CHECK((on.position.rightCols(1) - skill.demo_goal).norm() <= 1e-6);
}

TEST_CASE("phase stopping holds the skill back while the robot is held") {
  const dmp::SkillSpec& skill = dmp_test::arcSkill(Variant::modified);
  dmp::RolloutOptions options;
  options.phase_stop_gain_per_m2 = 1e4;
  dmp::Rollout free_run(skill, options), tracked(skill, options), held(skill, options);
  for (int i = 0; i < 500; ++i) {
    free_run.step(1e-3);
    tracked.step(1e-3, tracked.position());  // perfect tracking: identical to no phase stopping
    held.step(1e-3, skill.demo_start);       // the robot is stuck at the start
  }
  CHECK((tracked.position() - free_run.position()).norm() == 0.0);
  CHECK(held.phase() > free_run.phase());
  CHECK(held.phaseTime_s() < 0.5 * free_run.phaseTime_s());
  CHECK((held.position() - skill.demo_start).norm() < (free_run.position() - skill.demo_start).norm());
}

TEST_CASE("rollout step allocates nothing") {
  const dmp::SkillSpec& skill = dmp_test::arcSkill(Variant::modified);
  for (Integrator integrator : {Integrator::rk4, Integrator::semi_implicit_euler}) {
    dmp::RolloutOptions options;
    options.integrator = integrator;
    options.phase_stop_gain_per_m2 = 10;
    dmp::Rollout rollout(skill, options);
    const Eigen::VectorXd measured = skill.demo_start;
    const long before = test_support::allocationCount();
    for (int i = 0; i < 1500; ++i) rollout.step(1e-3, measured);
    CHECK(test_support::allocationCount() == before);
  }
}

TEST_CASE("rollout rejects mismatched dimensions and non-finite points") {
  const dmp::SkillSpec& skill = dmp_test::arcSkill(Variant::modified);
  dmp::RolloutOptions options;
  options.start = Eigen::Vector2d(0, 0);
  CHECK_THROWS_WITH(dmp::Rollout(skill, options), Catch::Contains("start") && Catch::Contains("2 components"));
  options.start.reset();
  options.goal = Eigen::Vector3d(0, std::nan(""), 0);
  CHECK_THROWS_WITH(dmp::Rollout(skill, options), Catch::Contains("goal") && Catch::Contains("finite"));
  options.goal.reset();
  options.tau_s = -1;
  CHECK_THROWS_AS(dmp::Rollout(skill, options), common::InputError);
  options.tau_s = 0;
  options.scale_c = 2;
  options.variant = Variant::rotation;
  CHECK_THROWS_WITH(dmp::Rollout(skill, options), Catch::Contains("modified"));
}

TEST_CASE("rollout with start equal to goal warns and still converges to the goal") {
  const dmp::SkillSpec& skill = dmp_test::arcSkill(Variant::rotation);
  dmp::RolloutOptions options;
  options.start = options.goal = Eigen::Vector3d(0.4, 0.1, 0.2);
  options.run_on = true;
  const dmp::Trajectory t = dmp::rolloutTrajectory(skill, options);
  REQUIRE(t.warnings.size() == 1);
  CHECK(t.position.allFinite());
  CHECK((t.position.rightCols(1) - *options.goal).norm() <= 1e-4);
}
