// Paper §III.A experiment 3 with the shipped files: start and end moved, sweep rotated by 90°. The
// same three skills (modified DMPs) must clean the table, and the strokes must run along the new
// direction.
#include <catch2/catch.hpp>
#include <cmath>

#include "tasks/wiping/run.hpp"
#include "wiping_fixture.hpp"

TEST_CASE("wiping the rotated experiment cleans the table", "[wiping]") {
  using namespace tasks::wiping;
  const auto spec = loadWipingSpec(wiping_test::sourcePath("experiments/wiping/rotated.json"));
  const WipingRunResult r = runWipingTrial(spec, spec.header.seeds.first);
  INFO(resultToJson(r).dump());
  CHECK(r.success);
  CHECK(r.parts_in_zone == r.parts);
  CHECK(r.parts >= 20);
  // While pressing, the pad moves along +y (the rotated sweep), hardly along x.
  double along = 0, across = 0;
  for (std::size_t i = 1; i < r.path.size(); ++i) {
    if (r.path[i].skill != 3 || r.path[i - 1].skill != 3 || r.path[i].normal_force_n < 1.0) continue;
    const Eigen::Vector3d d = r.path[i].pad_m - r.path[i - 1].pad_m;
    along += d.y();
    across += std::abs(d.x());
  }
  CHECK(along > 0.3 * r.stats.strokes_completed);
  CHECK(across < 0.15 * along);
}
