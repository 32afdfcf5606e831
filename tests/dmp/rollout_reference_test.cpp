// A rollout equals a plain RK4 / semi-implicit Euler integration of eq. 1-3 written out in the test,
// driven by the plain forcing sum of eq. 4-5 and 13 (reference_forcing.hpp): the fast paths of
// dmp::Rollout (windows, batched exp, cached forcing, precomputed 1/tau) change rounding only.
#include <catch2/catch.hpp>
#include <cmath>

#include "demo_factory.hpp"
#include "dmp/rollout.hpp"
#include "reference_forcing.hpp"

namespace {

// tau v' = k (g - x) - d v + M f(s),  tau x' = v,  s = exp(-alpha t / tau), integrated in t.
Eigen::MatrixXd referenceRollout(const dmp::SkillSpec& skill, const Eigen::VectorXd& goal, const Eigen::MatrixXd& M,
                                 double tau, double dt, int steps, dmp::Integrator integrator) {
  const Eigen::Index D = skill.dimension();
  Eigen::VectorXd x = skill.demo_start, v = Eigen::VectorXd::Zero(D);
  auto forcing = [&](double t) {
    return dmp_test::referenceForcing(skill.basis, skill.weights, M, std::exp(-skill.alpha * t / tau));
  };
  auto accel = [&](const Eigen::VectorXd& xs, const Eigen::VectorXd& vs, const Eigen::VectorXd& f) {
    return Eigen::VectorXd((skill.k * (goal - xs) - skill.d * vs + f) / tau);
  };
  Eigen::MatrixXd out(D, steps + 1);
  out.col(0) = x;
  for (int i = 0; i < steps; ++i) {
    const double t = i * dt;
    if (integrator == dmp::Integrator::rk4) {
      const Eigen::VectorXd f1 = forcing(t), f2 = forcing(t + dt / 2), f4 = forcing(t + dt);
      const Eigen::VectorXd k1x = v / tau, k1v = accel(x, v, f1);
      const Eigen::VectorXd x2 = x + dt / 2 * k1x, v2 = v + dt / 2 * k1v;
      const Eigen::VectorXd k2x = v2 / tau, k2v = accel(x2, v2, f2);
      const Eigen::VectorXd x3 = x + dt / 2 * k2x, v3 = v + dt / 2 * k2v;
      const Eigen::VectorXd k3x = v3 / tau, k3v = accel(x3, v3, f2);
      const Eigen::VectorXd x4 = x + dt * k3x, v4 = v + dt * k3v;
      const Eigen::VectorXd k4x = v4 / tau, k4v = accel(x4, v4, f4);
      x += dt / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
      v += dt / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    } else {
      v += dt * accel(x, v, forcing(t));
      x += dt * v / tau;
    }
    out.col(i + 1) = x;
  }
  return out;
}

}  // namespace

TEST_CASE("rollout equals a reference integration of eq 1 to 3 with the reference forcing") {
  const dmp::SkillSpec& skill = dmp_test::arcSkill(dmp::Variant::modified);
  const Eigen::Vector3d goal(0.1, 0.35, 0.05);
  for (dmp::Integrator integrator : {dmp::Integrator::rk4, dmp::Integrator::semi_implicit_euler}) {
    dmp::RolloutOptions options;
    options.goal = goal;
    options.scale_c = 1.5;
    options.tau_s = 1.3;
    options.integrator = integrator;
    options.run_on = true;  // into s < the last center
    dmp::Rollout rollout(skill, options);
    const double dt = 1e-3;
    const int steps = 3000;
    const Eigen::MatrixXd expected =
        referenceRollout(skill, goal, rollout.forcingMatrix(), options.tau_s, dt, steps, integrator);
    const double extent = (goal - skill.demo_start).norm();
    double worst = 0;
    for (int i = 1; i <= steps; ++i) {
      rollout.step(dt);
      worst = std::max(worst, (rollout.position() - expected.col(i)).norm() / extent);
    }
    INFO(dmp::toString(integrator) << ": worst position difference " << worst << " of the start-goal distance");
    CHECK(worst < 1e-12);
  }
}
