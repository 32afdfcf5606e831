// Collision meshes of robot descriptions: hulls read from STL, OBJ and DAE files this test writes (a cube
// and a 64-sided cylinder) against the primitives' exact volume and inertia; package:// resolution through
// the robot file and through ROS_PACKAGE_PATH; the bad inputs; and the committed mesh arm
// (worlds/robots/ur5_mesh.json, scripts/make-mesh-arm) against the UR5's DH table and in contact.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "common/input_error.hpp"
#include "common/random.hpp"
#include "guarded_press.hpp"
#include "sim/mesh.hpp"
#include "sim_test_support.hpp"

namespace {

namespace fs = std::filesystem;
using sim_test::kPi;
using Triangle = std::array<Eigen::Vector3d, 3>;

fs::path scratch() {
  const fs::path dir = fs::temp_directory_path() / ("skill_mesh_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir;
}

std::vector<Triangle> cube(double side_m) {
  const double h = side_m / 2;
  std::vector<Triangle> out;
  // Two triangles per face, from the face's four corners; the loader only needs the vertices right.
  for (int axis = 0; axis < 3; ++axis)
    for (double sign : {-1.0, 1.0}) {
      std::array<Eigen::Vector3d, 4> c;
      for (int k = 0; k < 4; ++k) {
        Eigen::Vector3d p;
        p[axis] = sign * h;
        p[(axis + 1) % 3] = (k == 1 || k == 2) ? h : -h;
        p[(axis + 2) % 3] = (k >= 2) ? h : -h;
        c[static_cast<std::size_t>(k)] = p;
      }
      out.push_back({c[0], c[1], c[2]});
      out.push_back({c[0], c[2], c[3]});
    }
  return out;
}

// A regular `sides`-gon prism of circumradius r along z, centred on the origin.
std::vector<Triangle> cylinder(double r, double length, int sides) {
  std::vector<Triangle> out;
  const Eigen::Vector3d top(0, 0, length / 2), bottom(0, 0, -length / 2);
  for (int k = 0; k < sides; ++k) {
    const double a0 = 2 * kPi * k / sides, a1 = 2 * kPi * (k + 1) / sides;
    const Eigen::Vector3d p0(r * std::cos(a0), r * std::sin(a0), 0), p1(r * std::cos(a1), r * std::sin(a1), 0);
    out.push_back({p0 + bottom, p1 + bottom, p1 + top});
    out.push_back({p0 + bottom, p1 + top, p0 + top});
    out.push_back({bottom, p1 + bottom, p0 + bottom});
    out.push_back({top, p0 + top, p1 + top});
  }
  return out;
}

std::string writeStl(const std::string& name, const std::vector<Triangle>& tris) {
  const fs::path path = scratch() / name;
  std::ofstream f(path, std::ios::binary);
  const std::string header(80, ' ');
  f.write(header.data(), 80);
  const auto count = static_cast<std::uint32_t>(tris.size());
  f.write(reinterpret_cast<const char*>(&count), 4);
  for (const Triangle& t : tris) {
    float values[12] = {0, 0, 0};
    for (int v = 0; v < 3; ++v)
      for (int k = 0; k < 3; ++k) values[3 + 3 * v + k] = static_cast<float>(t[static_cast<std::size_t>(v)][k]);
    f.write(reinterpret_cast<const char*>(values), sizeof values);
    f.write("\0\0", 2);
  }
  return path.string();
}

std::string writeObj(const std::string& name, const std::vector<std::vector<Triangle>>& objects) {
  const fs::path path = scratch() / name;
  std::ofstream f(path);
  f.precision(17);
  int base = 1;
  for (std::size_t o = 0; o < objects.size(); ++o) {
    f << "o piece" << o << "\n";
    for (const Triangle& t : objects[o])
      for (const auto& p : t) f << "v " << p.x() << " " << p.y() << " " << p.z() << "\n";
    for (std::size_t i = 0; i < objects[o].size(); ++i, base += 3) f << "f " << base << " " << base + 1 << " " << base + 2 << "\n";
  }
  return path.string();
}

std::string writeDae(const std::string& name, const std::vector<Triangle>& tris, const std::string& unit_m = "1") {
  const fs::path path = scratch() / name;
  std::ofstream f(path);
  f.precision(17);
  f << R"(<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
<asset><unit name="u" meter=")" << unit_m << R"("/><up_axis>Y_UP</up_axis></asset>
<library_geometries><geometry id="g"><mesh><source id="p"><float_array id="a" count=")" << 9 * tris.size() << "\">";
  for (const Triangle& t : tris)
    for (const auto& p : t) f << p.x() << " " << p.y() << " " << p.z() << " ";
  f << R"(</float_array><technique_common><accessor source="#a" count=")" << 3 * tris.size() << R"(" stride="3">
<param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/></accessor></technique_common></source>
<vertices id="v"><input semantic="POSITION" source="#p"/></vertices><triangles count=")" << tris.size() << R"("><input semantic="VERTEX" source="#v" offset="0"/><p>)";
  for (std::size_t i = 0; i < 3 * tris.size(); ++i) f << i << " ";
  f << R"(</p></triangles></mesh></geometry></library_geometries>
<library_visual_scenes><visual_scene id="s"><node id="n"><instance_geometry url="#g"/></node></visual_scene></library_visual_scenes>
<scene><instance_visual_scene url="#s"/></scene></COLLADA>
)";
  return path.string();
}

sim::HullVertices onlyHull(const std::string& path, const Eigen::Vector3d& scale = Eigen::Vector3d::Ones()) {
  const std::vector<sim::HullVertices> hulls = sim::readMeshHulls(path, scale, "robot.urdf", "<mesh>");
  REQUIRE(hulls.size() == 1);
  return hulls.front();
}

Eigen::Matrix3d boxInertia(const Eigen::Vector3d& size, double mass) {
  const Eigen::Vector3d s2 = size.cwiseProduct(size);
  return Eigen::Vector3d(s2.y() + s2.z(), s2.x() + s2.z(), s2.x() + s2.y()).asDiagonal() * (mass / 12);
}

std::string meshError(const std::string& path, const Eigen::Vector3d& scale = Eigen::Vector3d::Ones()) {
  try {
    sim::readMeshHulls(path, scale, "robot.urdf", "<link name=\"l\">: <mesh>");
  } catch (const common::InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("a cube mesh in STL, OBJ and DAE is its box: volume and inertia exact", "[sim][robot][mesh]") {
  const double side = 0.1;
  const Eigen::Matrix3d expected = boxInertia(Eigen::Vector3d::Constant(side), side * side * side);
  for (const std::string& path : {writeStl("cube.stl", cube(side)), writeObj("cube.obj", {cube(side)}), writeDae("cube.dae", cube(side))}) {
    INFO(path);
    const sim::HullVertices hull = onlyHull(path);
    CHECK(hull.size() == 8);
    const sim::HullMassProperties m = sim::hullMassProperties(hull);
    CHECK(m.volume_m3 == Approx(side * side * side).epsilon(1e-6));  // STL stores floats
    CHECK(m.centroid_m.norm() < 1e-9);
    CHECK((m.unit_density_inertia - expected).norm() < 1e-6 * expected.norm());
  }
}

TEST_CASE("a 64-sided cylinder mesh has the prism's exact volume and inertia, within 0.4 % of the round cylinder's",
          "[sim][robot][mesh]") {
  const double r = 0.04, length = 0.12;
  const int sides = 64;
  const double theta = 2 * kPi / sides;
  const double volume = 0.5 * sides * r * r * std::sin(theta) * length;
  // Each fan triangle (0, p_i, p_i+1) of the n-gon has polar moment A r² (2 + cos θ)/6.
  const double izz = volume * r * r * (2 + std::cos(theta)) / 6;
  const double ixx = volume * (r * r * (2 + std::cos(theta)) / 12 + length * length / 12);
  for (const std::string& path : {writeStl("cylinder.stl", cylinder(r, length, sides)),
                                  writeObj("cylinder.obj", {cylinder(r, length, sides)})}) {
    INFO(path);
    const sim::HullMassProperties m = sim::hullMassProperties(onlyHull(path));
    CHECK(m.volume_m3 == Approx(volume).epsilon(1e-6));
    CHECK(m.unit_density_inertia(2, 2) == Approx(izz).epsilon(1e-5));
    CHECK(m.unit_density_inertia(0, 0) == Approx(ixx).epsilon(1e-5));
    CHECK(m.unit_density_inertia(1, 1) == Approx(ixx).epsilon(1e-5));
    CHECK(std::abs(m.unit_density_inertia(0, 1)) < 1e-6 * ixx);
    const double round_volume = kPi * r * r * length;
    CHECK(std::abs(m.volume_m3 / round_volume - 1) < 0.004);
    CHECK(std::abs(m.unit_density_inertia(2, 2) / (0.5 * round_volume * r * r) - 1) < 0.004);
  }
}

TEST_CASE("hull mass properties move with the mesh: rotation, translation and the URDF's scale", "[sim][robot][mesh]") {
  const sim::HullVertices hull = onlyHull(writeObj("cube_for_scale.obj", {cube(1.0)}));
  const Eigen::Vector3d scale(0.2, 0.1, 0.05);
  const sim::HullMassProperties scaled = sim::hullMassProperties(onlyHull(writeObj("cube_scaled.obj", {cube(1.0)}), scale));
  CHECK(scaled.volume_m3 == Approx(scale.prod()).epsilon(1e-12));
  CHECK((scaled.unit_density_inertia - boxInertia(scale, scale.prod())).norm() < 1e-12);
  common::Random rng(3);
  for (int n = 0; n < 20; ++n) {
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.linear() = Eigen::Quaterniond(rng.normal(), rng.normal(), rng.normal(), rng.normal()).normalized().toRotationMatrix();
    t.translation() << rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1);
    sim::HullVertices moved;
    for (const auto& p : hull) moved.push_back(t * p.cwiseProduct(scale));
    const sim::HullMassProperties m = sim::hullMassProperties(moved);
    CHECK(m.volume_m3 == Approx(scaled.volume_m3).epsilon(1e-9));
    CHECK((m.centroid_m - t.translation()).norm() < 1e-9);
    const Eigen::Matrix3d expected = t.linear() * scaled.unit_density_inertia * t.linear().transpose();
    CHECK((m.unit_density_inertia - expected).norm() < 1e-9 * expected.norm());
  }
}

TEST_CASE("each object of a mesh file is its own convex piece; a DAE is read as ROS tools read it", "[sim][robot][mesh]") {
  // An L: two boxes side by side. One hull would fill the corner; two pieces keep the L's volume.
  std::vector<Triangle> right = cube(0.1);
  for (auto& t : right)
    for (auto& p : t) p.x() += 0.1;
  const auto hulls = sim::readMeshHulls(writeObj("two.obj", {cube(0.1), right}), Eigen::Vector3d::Ones(), "r.urdf", "<mesh>");
  REQUIRE(hulls.size() == 2);
  CHECK(sim::hullMassProperties(hulls[0]).volume_m3 + sim::hullMassProperties(hulls[1]).volume_m3 == Approx(2e-3));
  // A DAE's <unit> and <up_axis> live in Assimp's root transform, which RViz and MoveIt drop for .dae:
  // a cube 0.2 m along x stays there, in the file's numbers, whatever the file says its unit and up are.
  std::vector<Triangle> shifted = cube(0.1);
  for (auto& t : shifted)
    for (auto& p : t) p.x() += 0.2;
  const auto as_ros = sim::hullMassProperties(onlyHull(writeDae("cube_mm.dae", shifted, "0.001")));
  CHECK(as_ros.volume_m3 == Approx(1e-3).epsilon(1e-6));
  CHECK((as_ros.centroid_m - Eigen::Vector3d(0.2, 0, 0)).norm() < 1e-7);  // Assimp reads floats
  // decimateHull keeps the hull's extremes: a cylinder's 128 vertices to 32 lose little volume.
  const sim::HullVertices fine = onlyHull(writeStl("fine.stl", cylinder(0.05, 0.1, 64)));
  REQUIRE(fine.size() == 128);
  const sim::HullVertices coarse = sim::decimateHull(fine, 32);
  CHECK(coarse.size() == 32);
  CHECK(sim::hullMassProperties(coarse).volume_m3 > 0.9 * sim::hullMassProperties(fine).volume_m3);
}

TEST_CASE("mesh files a link cannot use are one error naming the URDF, the element and the file", "[sim][robot][mesh][errors]") {
  const std::string missing = (scratch() / "nowhere.stl").string();
  CHECK_THAT(meshError(missing), Catch::Contains("robot.urdf") && Catch::Contains("<mesh>") &&
                                     Catch::Contains("cannot open the mesh file") && Catch::Contains("nowhere.stl"));
  const fs::path garbage = scratch() / "garbage.stl";
  std::ofstream(garbage) << "this is not a mesh\n";
  CHECK_THAT(meshError(garbage.string()), Catch::Contains("cannot read the mesh file"));
  const fs::path empty_obj = scratch() / "empty.obj";
  std::ofstream(empty_obj) << "# nothing\n";
  const std::string empty = meshError(empty_obj.string());
  CHECK_THAT(empty, Catch::Contains("empty.obj"));
  CHECK((empty.find("holds no triangle") != std::string::npos || empty.find("cannot read") != std::string::npos));
  const std::string flat = writeStl("flat.stl", {Triangle{Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 1, 0)},
                                                 Triangle{Eigen::Vector3d(1, 1, 0), Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 1, 0)}});
  CHECK_THAT(meshError(flat), Catch::Contains("is flat"));
  const std::string ok = writeStl("ok.stl", cube(0.1));
  CHECK_THAT(meshError(ok, Eigen::Vector3d(1, std::nan(""), 1)), Catch::Contains("scale must be finite"));
  CHECK_THAT(meshError(ok, Eigen::Vector3d(1, 0, 1)), Catch::Contains("scale must be finite and non-zero"));
  CHECK(meshError(ok).empty());
}

TEST_CASE("package:// URIs resolve through the robot file's map first, then ROS_PACKAGE_PATH", "[sim][robot][mesh]") {
  const fs::path root = scratch() / "ws";
  fs::create_directories(root / "src_a" / "arm_description" / "meshes");
  fs::create_directories(root / "mapped" / "meshes");
  fs::create_directories(root / "tool_description");
  sim::PackagePaths paths;
  paths.ros_package_path = (root / "nothing").string() + ":" + (root / "src_a").string() + "/:" + (root / "tool_description").string();
  const std::string urdf = (root / "robot.urdf").string();
  CHECK(sim::resolveMeshUri("package://arm_description/meshes/a.stl", urdf, paths, "<mesh>") ==
        (root / "src_a" / "arm_description").string() + "/meshes/a.stl");
  // An entry that is itself the package (rospack finds a package at the root of an entry too).
  CHECK(sim::resolveMeshUri("package://tool_description/t.obj", urdf, paths, "<mesh>") ==
        (root / "tool_description").string() + "/t.obj");
  paths.packages["arm_description"] = (root / "mapped").string();
  CHECK(sim::resolveMeshUri("package://arm_description/meshes/a.stl", urdf, paths, "<mesh>") ==
        (root / "mapped").string() + "/meshes/a.stl");
  CHECK(sim::resolveMeshUri("meshes/b.stl", urdf, paths, "<mesh>") == (root / "meshes" / "b.stl").string());
  CHECK(sim::resolveMeshUri("file:///abs/c.dae", urdf, paths, "<mesh>") == "/abs/c.dae");
  const auto error = [&](const std::string& uri) {
    try {
      sim::resolveMeshUri(uri, urdf, paths, "<link name=\"l\">: <mesh>");
    } catch (const common::InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  CHECK_THAT(error("package://gripper_description/g.stl"),
             Catch::Contains("robot.urdf") && Catch::Contains("unknown package 'gripper_description'") &&
                 Catch::Contains("ROS_PACKAGE_PATH"));
  CHECK_THAT(error("package://arm_description"), Catch::Contains("is not package://NAME/PATH"));
  CHECK_THAT(error("https://example.org/m.stl"), Catch::Contains("unsupported URI scheme"));
}

TEST_CASE("the mesh arm's robot file finds its package both ways, and a run's bad inputs fail in parsing",
          "[sim][robot][mesh][errors]") {
  const std::string robot = sim_test::worldPath("robots/ur5_mesh.json");
  const sim::RobotSpec spec = sim::readRobotFile(robot);
  REQUIRE(spec.chain);
  CHECK(spec.packages.count("ur5_mesh_description") == 1);
  // Without the map, through ROS_PACKAGE_PATH, as a ROS user has it.
  common::Json doc = common::readJsonFile(robot);
  doc.erase("packages");
  const fs::path copy = fs::path(sim_test::worldPath("robots")) / ("ur5_mesh_no_map_" + std::to_string(::getpid()) + ".json");
  std::ofstream(copy) << doc.dump();
  const char* previous = std::getenv("ROS_PACKAGE_PATH");
  const std::string saved = previous ? previous : "";
  ::setenv("ROS_PACKAGE_PATH", "/nonexistent", 1);
  std::string unknown;
  try {
    sim::readRobotFile(copy.string());
  } catch (const common::InputError& e) {
    unknown = e.what();
  }
  ::setenv("ROS_PACKAGE_PATH", ("/nonexistent:" + sim_test::worldPath("robots")).c_str(), 1);
  const sim::RobotSpec through_ros = sim::readRobotFile(copy.string());
  if (previous) ::setenv("ROS_PACKAGE_PATH", saved.c_str(), 1); else ::unsetenv("ROS_PACKAGE_PATH");
  fs::remove(copy);
  CHECK_THAT(unknown, Catch::Contains("ur5_mesh.urdf") && Catch::Contains("<link name=\"base_link\">") &&
                          Catch::Contains("unknown package 'ur5_mesh_description'"));
  CHECK(through_ros.chain != nullptr);
  CHECK(through_ros.urdf == spec.urdf);
  // A "packages" entry that is not a directory names its key.
  doc["packages"] = {{"ur5_mesh_description", "no_such_dir"}};
  std::ofstream(copy) << doc.dump();
  CHECK_THROWS_WITH(sim::readRobotFile(copy.string()), Catch::Contains("packages.ur5_mesh_description") && Catch::Contains("not a directory"));
  fs::remove(copy);
}

TEST_CASE("a URDF whose mesh has a NaN scale or a missing file is refused naming the element", "[sim][robot][mesh][errors]") {
  const std::string cube_path = writeStl("link.stl", cube(0.05));
  const auto urdf = [&](const std::string& mesh) {
    const fs::path path = scratch() / "one_link.urdf";
    std::ofstream(path) << R"(<?xml version="1.0"?><robot name="r"><link name="base"/>
<joint name="j" type="revolute"><parent link="base"/><child link="arm"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="10" velocity="1"/></joint>
<link name="arm"><inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
<collision><geometry>)" + mesh + R"(</geometry></collision></link></robot>)";
    common::Json robot = {{"urdf", path.string()}};
    common::Json world = sim_test::worldJson("peg_ring.json");
    world["robot"] = robot;
    try {
      sim::parseWorldSpec(world, sim_test::worldPath("peg_ring.json"));
    } catch (const common::InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  CHECK(urdf("<mesh filename=\"" + cube_path + "\" scale=\"2 2 2\"/>").empty());
  CHECK_THAT(urdf("<mesh filename=\"" + cube_path + "\" scale=\"1 nan 1\"/>"),
             Catch::Contains("one_link.urdf") && Catch::Contains("scale") && Catch::Contains("Link [arm]"));
  CHECK_THAT(urdf("<mesh filename=\"missing.stl\"/>"),
             Catch::Contains("one_link.urdf") && Catch::Contains("<link name=\"arm\">") && Catch::Contains("missing.stl"));
}

TEST_CASE("the mesh arm (UR5-like, tool0 re-framed) matches the UR5's DH table for 100 configurations", "[sim][robot][mesh]") {
  sim::World world(sim_test::pegRing({"robot=robots/ur5_mesh.json"}), 1);
  const sim_test::DhTable ur5 = {{0, -0.425, -0.39225, 0, 0, 0}, {0.089159, 0, 0, 0.10915, 0.09465, 0.0823},
                                 {kPi / 2, 0, 0, kPi / 2, -kPi / 2, 0}};
  common::Random rng(5);
  double worst_m = 0, worst_rad = 0;
  for (int n = 0; n < 100; ++n) {
    Eigen::VectorXd q(6);
    for (int i = 0; i < 6; ++i) q[i] = rng.uniform(-kPi, kPi);
    world.resetJointPositions(q);
    // base_link is the controller's base turned by π (the URDF's `base` frame), placed at yaw 0.
    const Eigen::Isometry3d expected = sim_test::dhFlangePose(ur5, q), got = world.flangePose();
    worst_m = std::max(worst_m, (expected.translation() - got.translation()).norm());
    worst_rad = std::max(worst_rad, Eigen::AngleAxisd(expected.linear().transpose() * got.linear()).angle());
  }
  INFO("worst " << worst_m << " m, " << worst_rad << " rad");
  CHECK(worst_m < 1e-8);
  CHECK(worst_rad < 1e-8);
  const std::vector<sim::ShapePrimitive> upper = world.linkShapes("link:upper_arm_link");
  REQUIRE(upper.size() == 2);  // the OBJ's tube and elbow
  CHECK(upper[0].kind == sim::ShapePrimitive::Kind::convex);
  CHECK(upper[0].hull_vertices_m.size() == 48);
}

TEST_CASE("the mesh arm presses the ring like the primitive arm: inserted at the centre, 6 N on the face off it",
          "[sim][robot][mesh][contact]") {
  for (const char* robot : {"robot=robots/ur5_mesh.json", "robot=robots/cobot6.json"}) {
    INFO(robot);
    const sim::WorldSpec spec = sim_test::pegRing({robot});
    const sim_test::PressResult centre = sim_test::guardedPress(spec, {0.0, 0.0});
    CHECK(centre.inserted);
    const sim_test::PressResult off = sim_test::guardedPress(spec, {0.0025, 0.0});
    CHECK(off.contact);
    CHECK_FALSE(off.inserted);
    CHECK(off.wrench[2] == Approx(6.0).margin(1.0));
    CHECK(off.wrench.allFinite());
  }
}
