// World files: every committed world parses; bad input names the file and key.
#include <catch2/catch.hpp>

#include "sim_test_support.hpp"
#include "support/temp_dir.hpp"

namespace {

std::string errorOf(const std::vector<std::string>& overrides) {
  try {
    sim_test::pegRing(overrides);
  } catch (const common::InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("committed world files parse", "[sim][spec]") {
  const auto ring = sim_test::pegRing();
  REQUIRE(ring.ring);
  CHECK(ring.ring->inner_diameter_m == Approx(0.040));
  CHECK(ring.tool.diameter_m == Approx(0.038));
  CHECK(ring.ring->pieces >= 32);
  CHECK(ring.contact.margin_m <= 2e-4);
  const auto table = sim::loadWorldSpec(sim_test::worldPath("tabletop.json"));
  REQUIRE(table.parts);
  CHECK(table.parts->count >= 20);
  CHECK(table.tool.type == sim::ToolShape::box);
}

TEST_CASE("overrides reach nested keys", "[sim][spec]") {
  const auto spec = sim_test::pegRing({"contact.model=hunt_crossley", "ring.chamfer_m=0.001",
                                       "materials.steel.friction=0.7", "impedance.stiffness_n_per_m=[1,2,3]"});
  CHECK(spec.contact.model == sim::ContactModel::hunt_crossley);
  CHECK(spec.ring->chamfer_m == 0.001);
  CHECK(spec.materials.at("steel").friction == 0.7);
  CHECK(spec.impedance.stiffness_n_per_m == Eigen::Vector3d(1, 2, 3));
}

TEST_CASE("the crescent is reduced by default only where the reduction is exact", "[sim][spec]") {
  CHECK(sim_test::pegRing().contact.reduce_crescent);
  CHECK(sim_test::pegRing({"contact.model=rigid"}).contact.reduce_crescent);
  CHECK_FALSE(sim_test::pegRing({"contact.model=hunt_crossley"}).contact.reduce_crescent);
  CHECK_FALSE(sim_test::pegRing({"contact.reduce_crescent=false"}).contact.reduce_crescent);
}

TEST_CASE("bad world input is rejected with the key path", "[sim][spec]") {
  CHECK_THAT(errorOf({"ring.inner_diamter_m=0.04"}), Catch::Contains("ring.inner_diamter_m"));
  CHECK_THAT(errorOf({"contact.model=soft"}), Catch::Contains("contact.model"));
  CHECK_THAT(errorOf({"contact.model=hunt_crossley", "contact.reduce_crescent=true"}),
             Catch::Contains("contact.reduce_crescent"));
  CHECK_THAT(errorOf({"contact.model=rigid", "contact.reduce_crescent=true"}), Catch::Equals(""));
  CHECK_THAT(errorOf({"contact.margin_m=0.04"}), Catch::Contains("contact.margin_m"));
  CHECK_THAT(errorOf({"ring.pieces=8"}), Catch::Contains("ring.pieces"));
  CHECK_THAT(errorOf({"ring.outer_diameter_m=0.03"}), Catch::Contains("ring.outer_diameter_m"));
  CHECK_THAT(errorOf({"tool.diameter_m=0.041"}), Catch::Contains("tool.diameter_m"));
  CHECK_THAT(errorOf({"tool.material=gold"}), Catch::Contains("tool.material"));
  CHECK_THAT(errorOf({"sensor.bias=[1,2]"}), Catch::Contains("sensor.bias"));
  CHECK_THAT(errorOf({"kind=experiment"}), Catch::Contains("kind"));
  CHECK_THAT(errorOf({"dt_s=-1"}), Catch::Contains("dt_s"));
  CHECK_THAT(errorOf({"impedance.stiffness_n_per_m=[1,-2,3]"}), Catch::Contains("impedance.stiffness_n_per_m"));
  CHECK_THAT(errorOf({"tool.end_crown_radius_m=0.02"}), Catch::Contains("tool.end_crown_radius_m"));
  CHECK_THAT(errorOf({"tool.end_crown_radius_m=-1"}), Catch::Contains("tool.end_crown_radius_m"));
  CHECK_THAT(errorOf({"ring.inner_diameter_m=0.04"}), Catch::Equals(""));
}

TEST_CASE("a peg file without end_crown_radius_m keeps a flat end", "[sim][spec]") {
  common::Json doc = sim_test::worldJson("peg_ring.json");
  doc["tool"].erase("end_crown_radius_m");
  CHECK(sim::parseWorldSpec(doc, "no crown").tool.end_crown_radius_m == 0.0);
  CHECK(sim_test::pegRing({"tool.end_crown_radius_m=0.5"}).tool.end_crown_radius_m == 0.5);
}

TEST_CASE("world file errors name the file", "[sim][spec]") {
  test_support::TempDir dir;
  const auto path = dir.write("w.json", R"({"kind": "world", "materials": {"wood": {}}, "tool": {"type": "peg"}})");
  CHECK_THROWS_WITH(sim::loadWorldSpec(path), Catch::Contains(path) && Catch::Contains("tool.material"));
}

TEST_CASE("nominal ring pose is the top face centre on the table", "[sim][spec]") {
  const auto spec = sim_test::pegRing();
  const sim::World world(spec, 1);
  const Eigen::Isometry3d nominal = sim::nominalRingPose(spec);
  CHECK(nominal.translation().z() == Approx(spec.ring->height_m + spec.ring->foot_height_m));
  CHECK((world.groundTruth().pose("ring").translation() - nominal.translation()).norm() < 1e-9);
}

TEST_CASE("tools are shapes; the committed worlds' 'peg' and 'wiper' read as cylinder and box", "[sim][spec]") {
  CHECK(sim_test::pegRing().tool.type == sim::ToolShape::cylinder);  // the file says "peg"
  CHECK(sim_test::pegRing({"tool.type=cylinder"}).tool.type == sim::ToolShape::cylinder);
  CHECK(sim_test::pegRing({"tool.type=sphere"}).tool.type == sim::ToolShape::sphere);
  CHECK(sim_test::pegRing({"tool.type=box"}).tool.type == sim::ToolShape::box);
  CHECK(sim_test::pegRing({"tool.type=wiper"}).tool.type == sim::ToolShape::box);
  // Messages offer the shapes' names only.
  const std::string message = errorOf({"tool.type=spoon"});
  CHECK_THAT(message, Catch::Contains("'cylinder', 'box', 'sphere'"));
  CHECK_THAT(message, !Catch::Contains("wiper"));
}

TEST_CASE("the ground truth is every body's pose, the same for every world", "[sim][spec]") {
  for (const char* file : {"peg_ring.json", "tabletop.json"}) {
    INFO(file);
    const sim::World world(sim::loadWorldSpec(sim_test::worldPath(file)), 3);
    const sim::GroundTruth truth = world.groundTruth();
    std::vector<Eigen::Isometry3d> poses;
    world.bodyPoses(poses);
    REQUIRE(truth.body_names == world.bodyNames());
    REQUIRE(truth.body_poses.size() == poses.size());
    for (std::size_t i = 0; i < poses.size(); ++i) CHECK(truth.body_poses[i].isApprox(poses[i], 0.0));
    CHECK(truth.tool_tip_pose.isApprox(world.toolTipPose(), 0.0));
    CHECK(truth.pose("tool").isApprox(truth.body_poses[2 + (world.spec().ring ? 1 : 0)], 0.0));
    CHECK_THROWS_AS(truth.pose("no such body"), std::invalid_argument);
    const auto parts = truth.positions("part");
    CHECK(parts.size() == static_cast<std::size_t>(world.spec().parts ? world.spec().parts->count : 0));
    for (std::size_t i = 0; i < parts.size(); ++i) CHECK(parts[i] == truth.pose("part" + std::to_string(i)).translation());
  }
}
