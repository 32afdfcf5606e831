// A user's own URDF, written here: a gantry-like arm with a prismatic, a revolute and a fixed joint,
// and every supported collision primitive; and the errors for URDFs the loader must refuse.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "sim_test_support.hpp"
#include "support/temp_dir.hpp"

namespace {

namespace fs = std::filesystem;

std::string writeFile(const std::string& name, const std::string& text) {
  const fs::path dir = fs::temp_directory_path() / ("skill_robot_urdf_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path path = dir / name;
  std::ofstream(path) << text;
  return path.string();
}

// A column with a vertical slider (prismatic z, limits ±0.1 m) and a wrist turning about the vertical
// (revolute z, ±1 rad); the flange hangs below the wrist on a fixed joint, tool mount facing up.
std::string sliderUrdf(const std::string& flange_collision = "") {
  return R"(<?xml version="1.0"?>
<robot name="slider">
  <link name="base"><collision><origin xyz="0 0 0.3"/><geometry><box size="0.05 0.05 0.6"/></geometry></collision></link>
  <joint name="lift" type="prismatic">
    <parent link="base"/><child link="carriage"/><origin xyz="0.5 0 0.35"/><axis xyz="0 0 1"/>
    <limit lower="-0.1" upper="0.1" velocity="0.5" effort="200"/><dynamics damping="2" friction="0.5"/>
  </joint>
  <link name="carriage">
    <inertial><origin xyz="0 0 0.02"/><mass value="2.0"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
    <collision><origin xyz="0 0 0.05"/><geometry><capsule radius="0.03" length="0.05"/></geometry></collision>
  </joint_placeholder>
  <joint name="twist" type="revolute">
    <parent link="carriage"/><child link="wrist"/><origin xyz="0 0 0" rpy="0 0 0.3"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" velocity="2" effort="20"/>
  </joint>
  <link name="wrist">
    <inertial><origin xyz="0 0 -0.02" rpy="0.2 0 0"/><mass value="0.8"/><inertia ixx="0.002" ixy="0.0001" ixz="0" iyy="0.003" iyz="0" izz="0.002"/></inertial>
    <collision><origin xyz="0 0 -0.02"/><geometry><sphere radius="0.025"/></geometry></collision>
  </link>
  <joint name="mount" type="fixed">
    <parent link="wrist"/><child link="flange"/><origin xyz="0 0 -0.05" rpy="0 0 0"/>
  </joint>
  <link name="flange">)" + flange_collision + R"(</link>
</robot>
)";
}

std::string fixedUrdf(const std::string& text) {
  std::string out = text;
  const std::string placeholder = "</joint_placeholder>";
  out.replace(out.find(placeholder), placeholder.size(), "</link>");
  return out;
}

sim::WorldSpec sliderWorld(const std::string& urdf_path) {
  common::Json doc = sim_test::worldJson("peg_ring.json");
  // A 500 Hz controller two steps late: the Jacobian-transpose law (the operational-space law's light apparent
  // mass needs a prompt 1 kHz loop, arm_controller.hpp).
  doc["robot"] = {{"urdf", urdf_path}, {"flange_link", "flange"}, {"controller_rate_hz", 500}, {"latency_steps", 2},
                  {"inertia_shaping", false}};
  doc["flange"]["start_position_m"] = {0.5, 0.0, 0.30};
  return sim::parseWorldSpec(doc, sim_test::worldPath("peg_ring.json"));
}

std::string loadError(const std::string& urdf_text) {
  const std::string path = writeFile("bad.urdf", urdf_text);
  try {
    sim::World world(sliderWorld(path), 1);
  } catch (const common::InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("a user URDF with prismatic, revolute and fixed joints loads and follows commands", "[sim][robot]") {
  const std::string path = writeFile("slider.urdf", fixedUrdf(sliderUrdf()));
  sim::World world(sliderWorld(path), 1);
  REQUIRE(world.jointPositions().size() == 2);
  // Start 0.30 m: the carriage at 0.35 - 0.05 flange drop = 0.30 with the lift at 0.
  CHECK(world.jointPositions()[0] == Approx(0.0).margin(1e-7));
  CHECK(world.flangePose().translation().isApprox(Eigen::Vector3d(0.5, 0, 0.30), 1e-7));

  Eigen::Isometry3d lower = world.flangePose();
  lower.translation().z() -= 0.04;
  world.commandFlangePose(lower);
  sim_test::run(world, 2.0);
  CHECK(world.jointPositions()[0] == Approx(-0.04).margin(2e-3));  // friction 0.5 N / K 5000: 0.1 mm
  CHECK(world.flangePose().translation().z() == Approx(0.26).margin(2e-3));

  SECTION("the prismatic joint's limit holds under a command far beyond it") {
    Eigen::Isometry3d far = world.flangePose();
    far.translation().z() = 0.0;  // 0.2 m below the lower limit (-0.1 m)
    world.commandFlangePose(far);
    double lowest = 1.0;
    for (int i = 0; i < 2000; ++i) {
      world.step();
      lowest = std::min(lowest, world.jointPositions()[0]);
    }
    CHECK(lowest >= -0.1 - 1e-3);
    CHECK(lowest <= -0.1 + 1e-3);  // it did go to the stop
  }
  SECTION("the revolute joint's limit holds under a command beyond it") {
    Eigen::Isometry3d turned = world.flangePose();
    turned.linear() = Eigen::AngleAxisd(2.5, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    world.commandFlangePose(turned);
    double highest = -1.0;
    for (int i = 0; i < 2000; ++i) {
      world.step();
      highest = std::max(highest, world.jointPositions()[1]);
    }
    CHECK(highest <= 1.0 + 1e-2);
    CHECK(highest >= 1.0 - 1e-2);
  }
}

TEST_CASE("URDFs the arm loader cannot use are refused with the file and the element", "[sim][robot][errors]") {
  const std::string good = fixedUrdf(sliderUrdf());
  auto with = [&](const std::string& from, const std::string& to) {
    std::string text = good;
    REQUIRE(text.find(from) != std::string::npos);
    return text.replace(text.find(from), from.size(), to);
  };
  const std::string mesh = loadError(with(R"(<sphere radius="0.025"/>)", R"(<mesh filename="wrist.stl"/>)"));
  CHECK_THAT(mesh, Catch::Contains("bad.urdf") && Catch::Contains("<link name=\"wrist\">") && Catch::Contains("mesh"));
  const std::string floating = loadError(with(R"(name="twist" type="revolute")", R"(name="twist" type="floating")"));
  CHECK_THAT(floating, Catch::Contains("<joint name=\"twist\">") && Catch::Contains("unsupported joint type"));
  const std::string massless = loadError(with(R"(<mass value="0.8"/>)", R"(<mass value="0"/>)"));
  CHECK_THAT(massless, Catch::Contains("<link name=\"wrist\">"));
  const std::string inertia = loadError(with(R"(ixx="0.002")", R"(ixx="0.02")"));
  CHECK_THAT(inertia, Catch::Contains("<link name=\"wrist\">") && Catch::Contains("triangle"));
  const std::string xml = loadError("<robot name=\"x\"><link name=\"a\">");
  CHECK_THAT(xml, Catch::Contains("bad.urdf") && Catch::Contains("XML"));
  const std::string empty = loadError("");
  CHECK_THAT(empty, Catch::Contains("bad.urdf"));
  const std::string dangling = loadError(with(R"(<parent link="wrist"/>)", R"(<parent link="nowhere"/>)"));
  CHECK_THAT(dangling, Catch::Contains("bad.urdf") && Catch::Contains("not a valid URDF"));
  const std::string no_flange = loadError(with(R"(<link name="flange">)", R"(<link name="flange2">)"));
  CHECK_THAT(no_flange, Catch::Contains("bad.urdf"));
  for (const auto& message : {mesh, floating, massless, inertia, xml, empty, dangling, no_flange})
    CHECK(message.find('\n') == std::string::npos);
}

TEST_CASE("the world's robot key is checked like every other key", "[sim][robot][errors]") {
  common::Json doc = sim_test::worldJson("peg_ring.json");
  doc["robot"] = {{"urdf", "robots/cobot6.urdf"}, {"latency_step", 1}};
  CHECK_THROWS_WITH(sim::parseWorldSpec(doc, sim_test::worldPath("peg_ring.json")), Catch::Contains("latency_step"));
  doc["robot"] = {{"urdf", "robots/missing.urdf"}};
  CHECK_THROWS_WITH(sim::parseWorldSpec(doc, sim_test::worldPath("peg_ring.json")), Catch::Contains("missing.urdf"));
  doc["robot"] = 3;
  CHECK_THROWS_AS(sim::parseWorldSpec(doc, sim_test::worldPath("peg_ring.json")), common::InputError);
  doc["robot"] = "robots/no_such_robot.json";
  CHECK_THROWS_AS(sim::parseWorldSpec(doc, sim_test::worldPath("peg_ring.json")), common::InputError);
}

TEST_CASE("the URDF is read once, when the world is parsed: every World of the spec shares it", "[sim][robot]") {
  test_support::TempDir dir;
  const std::string urdf = dir.write("arm.urdf", common::readTextFile(sim_test::worldPath("robots/cobot6.urdf")));
  common::Json doc = sim_test::worldJson("peg_ring.json");
  doc["robot"] = common::readJsonFile(sim_test::worldPath("robots/cobot6.json"));
  doc["robot"].erase("kind");
  doc["robot"]["urdf"] = urdf;
  const sim::WorldSpec spec = sim::parseWorldSpec(doc, sim_test::worldPath("peg_ring.json"));
  REQUIRE(spec.robot);
  REQUIRE(spec.robot->chain != nullptr);
  const sim::World before(spec, 4);
  std::filesystem::remove(urdf);  // a World that read the file again would now fail
  sim::World after(spec, 4);
  CHECK(after.jointPositions() == before.jointPositions());
  CHECK(after.bodyNames() == before.bodyNames());
  // A spec made in code, without the parsed chain, reads the file itself (here: it is gone).
  sim::WorldSpec by_hand = spec;
  by_hand.robot->chain = nullptr;
  CHECK_THROWS_AS(sim::World(by_hand, 4), common::InputError);
}
