// Stroke planning from perceived part positions: optimality of the lane, a landing point free of
// parts, and invariance under moving and rotating the whole scene.
#include <Eigen/Geometry>
#include <catch2/catch.hpp>
#include <cmath>

#include "common/random.hpp"
#include "tasks/wiping/sweep_plan.hpp"

namespace {

using namespace tasks::wiping;

std::vector<Eigen::Vector3d> randomParts(common::Random& rng, int n) {
  std::vector<Eigen::Vector3d> parts;
  for (int i = 0; i < n; ++i) parts.emplace_back(rng.uniform(0.35, 0.65), rng.uniform(-0.15, 0.15), 0.0075);
  return parts;
}

SceneGeometry bigTable() {
  SceneGeometry g;
  g.table_min_m = {-2, -2};
  g.table_max_m = {2, 2};
  return g;
}

}  // namespace

TEST_CASE("wiping plan covers the most parts a pad-wide lane can", "[wiping]") {
  common::Random rng(GENERATE(1, 2, 3, 4, 5));
  const auto parts = randomParts(rng, 24);
  CleaningSpec cleaning;
  const SweepFrame frame = SweepFrame::fromCleaning(cleaning);
  const SceneGeometry g = bigTable();
  const StrokePlan plan = planStroke(frame, g, cleaning, parts);
  REQUIRE(plan.valid);
  // Brute force over lane centres on a 0.1 mm grid.
  const double band = g.pad_width_m - g.part_size_m;
  int best = 0;
  for (double c = -0.3; c <= 0.3; c += 1e-4) {
    int n = 0;
    for (const auto& p : parts) n += std::abs(frame.toSweep(p.head<2>()).y() - c) <= 0.5 * band ? 1 : 0;
    best = std::max(best, n);
  }
  CHECK(plan.parts_in_lane == best);
  // The pad lands behind every part its footprint would touch.
  const Eigen::Vector2d s = frame.toSweep(plan.start_xy_m);
  for (const auto& p : parts) {
    const Eigen::Vector2d q = frame.toSweep(p.head<2>());
    if (std::abs(q.y() - s.y()) < 0.5 * g.pad_width_m + g.part_size_m)
      CHECK(q.x() - s.x() > 0.5 * g.pad_depth_m + 0.5 * g.part_size_m);
  }
  CHECK(frame.toSweep(plan.end_xy_m).x() > frame.length_m);
}

TEST_CASE("wiping plan is invariant under moving and rotating the scene", "[wiping]") {
  common::Random rng(GENERATE(7, 8, 9));
  const auto parts = randomParts(rng, 20);
  const double angle = GENERATE(0.5 * M_PI, 1.0, -2.5);
  const Eigen::Rotation2Dd rot(angle);
  const Eigen::Vector2d shift(0.2, -0.1);
  auto move = [&](const Eigen::Vector2d& p) -> Eigen::Vector2d { return rot * p + shift; };
  CleaningSpec a;
  CleaningSpec b = a;
  b.start_m = move(a.start_m);
  b.end_m = move(a.end_m);
  std::vector<Eigen::Vector3d> moved;
  for (const auto& p : parts) moved.emplace_back(move(p.head<2>()).x(), move(p.head<2>()).y(), p.z());
  const SceneGeometry g = bigTable();
  const StrokePlan pa = planStroke(SweepFrame::fromCleaning(a), g, a, parts);
  const StrokePlan pb = planStroke(SweepFrame::fromCleaning(b), g, b, moved);
  REQUIRE(pa.valid);
  REQUIRE(pb.valid);
  CHECK(pa.parts_in_lane == pb.parts_in_lane);
  CHECK(pa.lateral_m == Approx(pb.lateral_m).margin(1e-9));
  CHECK((move(pa.start_xy_m) - pb.start_xy_m).norm() < 1e-9);
  CHECK((move(pa.end_xy_m) - pb.end_xy_m).norm() < 1e-9);
  CHECK(partsInEndZone(SweepFrame::fromCleaning(a), g, parts) == partsInEndZone(SweepFrame::fromCleaning(b), g, moved));
}

TEST_CASE("wiping plan is invalid when every reachable part is clean", "[wiping]") {
  CleaningSpec cleaning;
  const SweepFrame frame = SweepFrame::fromCleaning(cleaning);
  SceneGeometry g;  // table x in [0, 1], y in [-0.5, 0.5]
  const std::vector<Eigen::Vector3d> parts = {{0.8, 0.0, 0.0075},    // in the end zone
                                              {0.5, 0.0, -0.2}};     // fell off the table: unreachable
  CHECK_FALSE(planStroke(frame, g, cleaning, parts).valid);
  CHECK(partsInEndZone(frame, g, parts) == 1);
}
