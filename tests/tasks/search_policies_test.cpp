// The baselines: the spiral covers the disk without stepping over a 1 mm hole; random probing is uniform.
#include "tasks/peg_ring/search_policies.hpp"

#include <catch2/catch.hpp>

#include "common/random.hpp"

using tasks::peg_ring::spiralOffset;

TEST_CASE("spiral probes are one step apart along the curve and one pitch apart across turns") {
  const double pitch = 0.001, step = 0.001, b = pitch / (2 * M_PI);
  double prev_theta = 0;
  for (int k = 1; k < 200; ++k) {
    const Eigen::Vector2d p = spiralOffset(k, pitch, step), q = spiralOffset(k - 1, pitch, step);
    CHECK((p - q).norm() <= step * (1 + 1e-9));  // a chord is never longer than its arc
    CHECK((p - q).norm() > 0.5 * step);
    const double theta = p.norm() / b;  // r = bθ on the curve
    CHECK(theta > prev_theta);
    CHECK((p - p.norm() * Eigen::Vector2d(std::cos(theta), std::sin(theta))).norm() < 1e-12);
    prev_theta = theta;
  }
}

TEST_CASE("spiral with pitch and step at the clearance leaves no hole of the disk unprobed") {
  const double pitch = 0.001, step = 0.001, radius = 0.005;
  std::vector<Eigen::Vector2d> probes;
  for (int k = 0; spiralOffset(k, pitch, step).norm() < radius + pitch; ++k) probes.push_back(spiralOffset(k, pitch, step));
  common::Random rng(1);
  double worst = 0;
  for (int i = 0; i < 20000; ++i) {
    const Eigen::Vector2d x(rng.uniform(-radius, radius), rng.uniform(-radius, radius));
    if (x.norm() > radius) continue;
    double best = 1;
    for (const auto& p : probes) best = std::min(best, (p - x).norm());
    worst = std::max(worst, best);
  }
  // A hole whose centre is within the 1 mm clearance of a probe is found: the worst gap must be below it.
  CHECK(worst < 0.85 * pitch);
}

TEST_CASE("spiral policy restarts after covering the search disk") {
  tasks::peg_ring::PolicySpec spec;
  spec.search_radius_m = 0.002;
  tasks::peg_ring::SpiralPolicy policy(spec);
  policy.beginInsertion({0.1, 0.2});
  double max_r = 0;
  for (int a = 1; a < 100; ++a) max_r = std::max(max_r, (policy.nextPoint({}, a) - Eigen::Vector2d(0.1, 0.2)).norm());
  CHECK(max_r <= spec.search_radius_m + spec.spiral_pitch_m);
}

TEST_CASE("random probing is uniform over the uncertainty disk and reproducible by seed") {
  tasks::peg_ring::PolicySpec spec;
  spec.search_radius_m = 0.005;
  tasks::peg_ring::RandomPolicy a(spec, 42), b(spec, 42), c(spec, 43);
  const Eigen::Vector2d centre(0.3, -0.1);
  a.beginInsertion(centre);
  b.beginInsertion(centre);
  c.beginInsertion(centre);
  double r2 = 0, sx = 0;
  const int n = 20000;
  bool differs = false;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d p = a.nextPoint({}, i + 1);
    CHECK(p == b.nextPoint({}, i + 1));
    differs = differs || p != c.nextPoint({}, i + 1);
    const Eigen::Vector2d d = p - centre;
    REQUIRE(d.norm() <= spec.search_radius_m);
    r2 += d.squaredNorm();
    sx += d.x();
  }
  CHECK(differs);
  // Uniform over the disk: E[r²] = R²/2 (sd of the estimate ~ R²/(√12·√n)), E[x] = 0.
  CHECK(r2 / n == Approx(0.5 * 0.005 * 0.005).epsilon(0.02));
  CHECK(std::abs(sx / n) < 4 * 0.005 / 2 / std::sqrt(double(n)));
}
