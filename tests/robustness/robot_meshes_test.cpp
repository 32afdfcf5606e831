// A robot description with meshes, as a user brings one: `harness validate` on its robot file reads the
// URDF and every collision mesh, so each way a mesh can be wrong fails there (exit 2, one line naming the
// URDF, the link and the mesh), not later in a run; and a good one validates and runs a probe.
#include <fstream>

#include "workspace.hpp"

using robustness::sh;
using robustness::Workspace;

namespace {

// A copy of the committed mesh arm's package in the workspace, with one link's collision mesh replaced.
struct MeshArm {
  explicit MeshArm(const Workspace& ws) : ws_(ws) {
    robustness::fs::copy(robustness::shipped("worlds/robots/ur5_mesh_description"), ws.path() / "pkg",
                         robustness::fs::copy_options::recursive);
  }
  /// The robot file; `packages`: its "packages" member (empty: none).
  std::string robot(const std::string& packages = R"("packages": {"ur5_mesh_description": "pkg"},)") const {
    common::Json doc = common::readJsonFile(robustness::shipped("worlds/robots/ur5_mesh.json"));
    doc.erase("packages");
    doc["urdf"] = "pkg/urdf/ur5_mesh.urdf";
    std::string text = doc.dump(2);
    text.insert(1, "\n  " + packages);
    return ws_.write("ur5.json", text);
  }
  void replaceInUrdf(const std::string& from, const std::string& to) const {
    const std::string path = (ws_.path() / "pkg/urdf/ur5_mesh.urdf").string();
    std::ifstream in(path);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::size_t at = text.find(from);
    REQUIRE(at != std::string::npos);
    text.replace(at, from.size(), to);
    ws_.write("pkg/urdf/ur5_mesh.urdf", text);
  }
  const Workspace& ws_;
};

const std::string kWristMesh = R"(<mesh filename="package://ur5_mesh_description/meshes/collision/wrist_1.stl" scale="1 1 1"/>)";

}  // namespace

TEST_CASE("a mesh robot validates, then probes, through its robot file's packages") {
  Workspace ws;
  const MeshArm arm(ws);
  const std::string robot = arm.robot();
  const auto validate = ws.harness("validate " + sh(robot));
  INFO(validate.output);
  CHECK(validate.exit_code == 0);
  const auto probe = ws.harness("probe " + sh(robustness::shipped("worlds/peg_ring.json")) + " --offset 0.0025,0 --set " +
                                sh("robot=" + (ws.path() / "ur5.json").string()));
  INFO(probe.output);
  CHECK(probe.exit_code == 0);
  CHECK(probe.output.find("unsupported") == std::string::npos);
}

TEST_CASE("every way a collision mesh can be wrong is refused by validate, naming the URDF, link and mesh") {
  Workspace ws;
  const MeshArm arm(ws);
  SECTION("an unknown package") {
    ws.expectRefused("validate " + sh(arm.robot("")), "unknown package 'ur5_mesh_description'");
  }
  SECTION("a missing mesh file") {
    arm.replaceInUrdf(kWristMesh, R"(<mesh filename="package://ur5_mesh_description/meshes/collision/gone.stl"/>)");
    ws.expectRefused("validate " + sh(arm.robot()), "<link name=\"wrist_1_link\">: <mesh filename=\"package://ur5_mesh_description/meshes/collision/gone.stl\">: cannot open the mesh file");
  }
  SECTION("an unreadable mesh file") {
    ws.write("pkg/meshes/collision/wrist_1.stl", "not a mesh at all\n");
    ws.expectRefused("validate " + sh(arm.robot()), "cannot read the mesh file");
  }
  SECTION("an empty mesh") {
    ws.write("pkg/meshes/collision/empty.obj", "# no vertices\n");
    arm.replaceInUrdf(kWristMesh, R"(<mesh filename="package://ur5_mesh_description/meshes/collision/empty.obj"/>)");
    ws.expectRefused("validate " + sh(arm.robot()), "empty.obj");
  }
  SECTION("a NaN scale") {
    arm.replaceInUrdf(kWristMesh, R"(<mesh filename="package://ur5_mesh_description/meshes/collision/wrist_1.stl" scale="1 nan 1"/>)");
    ws.expectRefused("validate " + sh(arm.robot()), "ur5_mesh.urdf");
  }
  SECTION("a packages entry that is no directory") {
    ws.expectRefused("validate " + sh(arm.robot(R"("packages": {"ur5_mesh_description": "nowhere"},)")),
                     "packages.ur5_mesh_description");
  }
}
