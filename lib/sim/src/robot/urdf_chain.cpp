#include "urdf_chain.hpp"

#include <console_bridge/console.h>
#include <tinyxml2.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <map>
#include <mutex>
#include <set>

#include "common/input_error.hpp"

namespace sim::detail {
namespace {

[[noreturn]] void fail(const std::string& file, const std::string& message) {
  throw common::InputError({file, 0, 0, ""}, message);
}

// urdfdom reports through console_bridge (to stderr, several lines); keep its errors, on one line, instead
// (the first says what, the next which element: "Could not parse collision element for Link [arm]").
class UrdfErrors : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level < console_bridge::CONSOLE_BRIDGE_LOG_ERROR || count_++ >= 3) return;
    std::string line = text;
    for (char& c : line)
      if (c == '\n' || c == '\r') c = ' ';
    first += (first.empty() ? "" : "; ") + line;
  }
  std::string first;

 private:
  int count_ = 0;
};

// urdfdom 3.0 has no <capsule>: read the file with tinyxml2, turn each capsule into a cylinder of the
// same radius and length for urdfdom, and remember which collision elements were capsules.
std::string capsulesAsCylinders(const std::string& path, std::set<std::pair<std::string, int>>& capsules) {
  tinyxml2::XMLDocument doc;
  if (doc.LoadFile(path.c_str()) != tinyxml2::XML_SUCCESS) {
    if (doc.ErrorID() == tinyxml2::XML_ERROR_FILE_NOT_FOUND || doc.ErrorID() == tinyxml2::XML_ERROR_FILE_COULD_NOT_BE_OPENED)
      fail(path, "cannot open the URDF file");
    throw common::InputError({path, doc.ErrorLineNum(), 0, ""}, std::string("not valid XML: ") + doc.ErrorName());
  }
  tinyxml2::XMLElement* robot = doc.FirstChildElement("robot");
  if (!robot) fail(path, "no <robot> element");
  for (auto* link = robot->FirstChildElement("link"); link; link = link->NextSiblingElement("link")) {
    int index = 0;
    for (auto* c = link->FirstChildElement("collision"); c; c = c->NextSiblingElement("collision"), ++index) {
      auto* geometry = c->FirstChildElement("geometry");
      auto* capsule = geometry ? geometry->FirstChildElement("capsule") : nullptr;
      if (!capsule) continue;
      capsule->SetName("cylinder");
      capsules.insert({link->Attribute("name") ? link->Attribute("name") : "", index});
    }
  }
  tinyxml2::XMLPrinter printer;
  doc.Print(&printer);
  return printer.CStr();
}

urdf::ModelInterfaceSharedPtr parse(const std::string& xml, const std::string& path) {
  static std::mutex mutex;  // console_bridge's handler is process-global
  std::lock_guard<std::mutex> lock(mutex);
  UrdfErrors handler;
  console_bridge::useOutputHandler(&handler);
  urdf::ModelInterfaceSharedPtr model;
  std::string thrown;
  try {
    model = urdf::parseURDF(xml);
  } catch (const std::exception& e) {
    thrown = e.what();
  }
  console_bridge::restorePreviousOutputHandler();
  if (!model) fail(path, "not a valid URDF: " + (!thrown.empty() ? thrown : !handler.first.empty() ? handler.first : "urdfdom rejected it"));
  // urdfdom logs some errors and goes on without the element (a <mesh scale="1 nan 1"> drops the whole
  // <collision>): a link that silently loses its collision is worse than the error.
  if (!handler.first.empty()) fail(path, "not a valid URDF: " + handler.first);
  return model;
}

Eigen::Isometry3d toEigen(const urdf::Pose& pose) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() << pose.position.x, pose.position.y, pose.position.z;
  t.linear() = Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z)
                   .normalized()
                   .toRotationMatrix();
  return t;
}

bool finite(const Eigen::Isometry3d& t) { return t.matrix().allFinite(); }

void readInertial(const urdf::Link& link, ChainLink& out, const std::string& path) {
  const std::string where = "<link name=\"" + link.name + "\">";
  if (!link.inertial) {
    if (out.moving()) fail(path, where + ": a link on a moving joint needs an <inertial>");
    return;
  }
  const urdf::Inertial& in = *link.inertial;
  const Eigen::Isometry3d frame = toEigen(in.origin);
  Eigen::Matrix3d inertia;
  inertia << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
  if (!std::isfinite(in.mass) || in.mass < 0 || !inertia.allFinite() || !finite(frame))
    fail(path, where + ": <inertial> has a negative or non-finite value");
  if (out.moving() && in.mass <= 0) fail(path, where + ": <mass> must be > 0 on a moving link");
  const Eigen::Vector3d principal = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(inertia).eigenvalues();
  const double scale = std::max(principal.cwiseAbs().maxCoeff(), 1e-300);
  // Physical: positive semidefinite and each principal moment at most the sum of the other two.
  if (principal.minCoeff() < -1e-12 * scale || principal.maxCoeff() > principal.sum() - principal.maxCoeff() + 1e-9 * scale)
    fail(path, where + ": <inertia> is not a physical inertia tensor (not positive or violates the triangle inequality)");
  if (out.moving() && principal.maxCoeff() <= 0) fail(path, where + ": <inertia> must be > 0 on a moving link");
  out.mass_kg = in.mass;
  out.com_m = frame.translation();
  out.inertia_kg_m2 = frame.linear() * inertia * frame.linear().transpose();
}

void readCollisions(const urdf::Link& link, ChainLink& out, const std::string& path,
                    const std::set<std::pair<std::string, int>>& capsules, const PackagePaths& packages) {
  const std::string where = "<link name=\"" + link.name + "\">";
  int index = 0;
  for (const auto& collision : link.collision_array) {
    CollisionPrimitive c;
    c.origin = toEigen(collision->origin);
    const urdf::Geometry* g = collision->geometry.get();
    if (!g || !finite(c.origin)) fail(path, where + ": <collision> without usable <geometry> or <origin>");
    switch (g->type) {
      case urdf::Geometry::BOX: {
        const auto& d = static_cast<const urdf::Box*>(g)->dim;
        c.kind = CollisionPrimitive::Kind::box;
        c.box_size_m << d.x, d.y, d.z;
        if (!(c.box_size_m.array() > 0).all()) fail(path, where + ": <box size> must be > 0");
        break;
      }
      case urdf::Geometry::CYLINDER: {
        const auto* cyl = static_cast<const urdf::Cylinder*>(g);
        c.kind = capsules.count({link.name, index}) ? CollisionPrimitive::Kind::capsule : CollisionPrimitive::Kind::cylinder;
        c.radius_m = cyl->radius;
        c.length_m = cyl->length;
        if (!(c.radius_m > 0) || !(c.length_m > 0)) fail(path, where + ": <cylinder>/<capsule> radius and length must be > 0");
        break;
      }
      case urdf::Geometry::SPHERE:
        c.kind = CollisionPrimitive::Kind::sphere;
        c.radius_m = static_cast<const urdf::Sphere*>(g)->radius;
        if (!(c.radius_m > 0)) fail(path, where + ": <sphere radius> must be > 0");
        break;
      case urdf::Geometry::MESH: {
        const auto* mesh = static_cast<const urdf::Mesh*>(g);
        const std::string element = where + ": <mesh filename=\"" + mesh->filename + "\">";
        const std::string file = resolveMeshUri(mesh->filename, path, packages, element);
        const Eigen::Vector3d scale(mesh->scale.x, mesh->scale.y, mesh->scale.z);
        c.kind = CollisionPrimitive::Kind::convex;
        for (HullVertices& hull : readMeshHulls(file, scale, path, element)) {
          c.hull_vertices_m = std::move(hull);
          out.collisions.push_back(c);
        }
        ++index;
        continue;
      }
    }
    out.collisions.push_back(c);
    ++index;
  }
}

void readJoint(const urdf::Joint& joint, ChainLink& out, const std::string& path) {
  const std::string where = "<joint name=\"" + joint.name + "\">";
  out.joint_name = joint.name;
  out.joint_origin = toEigen(joint.parent_to_joint_origin_transform);
  if (!finite(out.joint_origin)) fail(path, where + ": <origin> is not finite");
  switch (joint.type) {
    case urdf::Joint::FIXED: out.joint_type = JointType::fixed; return;
    case urdf::Joint::REVOLUTE: out.joint_type = JointType::revolute; break;
    case urdf::Joint::CONTINUOUS: out.joint_type = JointType::continuous; break;
    case urdf::Joint::PRISMATIC: out.joint_type = JointType::prismatic; break;
    default: fail(path, where + ": unsupported joint type (revolute, continuous, prismatic and fixed are)");
  }
  out.axis << joint.axis.x, joint.axis.y, joint.axis.z;
  if (!out.axis.allFinite() || out.axis.norm() < 1e-9) fail(path, where + ": <axis> must be a non-zero vector");
  out.axis.normalize();
  if (joint.limits) {
    const urdf::JointLimits& l = *joint.limits;
    if (out.joint_type != JointType::continuous) {
      if (!(l.lower <= l.upper) || !std::isfinite(l.lower) || !std::isfinite(l.upper))
        fail(path, where + ": <limit> needs finite lower <= upper");
      out.lower = l.lower;
      out.upper = l.upper;
    }
    if (l.velocity > 0) out.max_velocity = l.velocity;
    if (l.effort > 0) out.max_effort = l.effort;
    if (!std::isfinite(l.velocity) || !std::isfinite(l.effort) || l.velocity < 0 || l.effort < 0)
      fail(path, where + ": <limit> velocity and effort must be finite and >= 0");
  }
  if (joint.dynamics) {
    out.damping = joint.dynamics->damping;
    out.friction = joint.dynamics->friction;
    if (!(out.damping >= 0) || !(out.friction >= 0) || !std::isfinite(out.damping) || !std::isfinite(out.friction))
      fail(path, where + ": <dynamics> damping and friction must be finite and >= 0");
  }
}

// A subtree hanging off the chain is dropped if it carries nothing (frames, visuals); otherwise it
// would change the dynamics, and only serial chains are supported.
void checkOffChain(const urdf::Link& link, const std::string& path) {
  const bool heavy = link.inertial && link.inertial->mass > 0;
  const bool moving = link.parent_joint && link.parent_joint->type != urdf::Joint::FIXED;
  if (heavy || moving || !link.collision_array.empty())
    fail(path, "<link name=\"" + link.name + "\">: branches off the base-flange chain with mass, collision or a " +
                   "moving joint (only serial chains are supported)");
  for (const auto& child : link.child_links) checkOffChain(*child, path);
}

}  // namespace

int UrdfChain::dof() const {
  int n = 0;
  for (const auto& l : links) n += l.moving() ? 1 : 0;
  return n;
}

namespace {

// The flange link seen from `flange`: its joint ends in the new frame, and everything stated in the old
// frame (axis, inertial, collisions) is restated in the new one.
void reframe(ChainLink& link, const Eigen::Isometry3d& flange) {
  const Eigen::Isometry3d to_new = flange.inverse();
  link.joint_origin = link.joint_origin * flange;
  link.axis = to_new.linear() * link.axis;
  link.com_m = to_new * link.com_m;
  link.inertia_kg_m2 = to_new.linear() * link.inertia_kg_m2 * to_new.linear().transpose();
  for (auto& c : link.collisions) c.origin = to_new * c.origin;
}

}  // namespace

UrdfChain loadUrdfChain(const std::string& path, const UrdfChainOptions& options) {
  const std::string& base_link = options.base_link;
  const std::string& flange_link = options.flange_link;
  std::set<std::pair<std::string, int>> capsules;
  const std::string xml = capsulesAsCylinders(path, capsules);
  const urdf::ModelInterfaceSharedPtr model = parse(xml, path);

  urdf::LinkConstSharedPtr base = base_link.empty() ? model->getRoot() : model->getLink(base_link);
  if (!base) fail(path, "no link named '" + base_link + "' (robot.base_link)");
  urdf::LinkConstSharedPtr tip;
  if (flange_link.empty()) {
    tip = base;
    while (tip->child_links.size() == 1) tip = tip->child_links.front();
    if (!tip->child_links.empty())
      fail(path, "<link name=\"" + tip->name + "\"> branches: name the flange link (robot.flange_link)");
  } else {
    tip = model->getLink(flange_link);
    if (!tip) fail(path, "no link named '" + flange_link + "' (robot.flange_link)");
  }
  std::vector<urdf::LinkConstSharedPtr> path_links;  // tip back to the child of base
  for (auto l = tip; l != base; l = l->getParent()) {
    if (!l->getParent()) fail(path, "<link name=\"" + tip->name + "\"> is not below <link name=\"" + base->name + "\">");
    path_links.push_back(l);
  }
  if (path_links.empty()) fail(path, "the flange link is the base link: no chain");

  UrdfChain chain;
  chain.source = path;
  chain.robot_name = model->getName();
  chain.base.name = base->name;
  readInertial(*base, chain.base, path);
  readCollisions(*base, chain.base, path, capsules, options.packages);
  std::set<std::string> on_chain{base->name};
  for (const auto& l : path_links) on_chain.insert(l->name);
  for (auto it = path_links.rbegin(); it != path_links.rend(); ++it) {
    const urdf::Link& link = **it;
    ChainLink out;
    out.name = link.name;
    readJoint(*link.parent_joint, out, path);
    if (link.parent_joint->mimic) fail(path, "<joint name=\"" + out.joint_name + "\">: <mimic> is not supported");
    readInertial(link, out, path);
    readCollisions(link, out, path, capsules, options.packages);
    chain.links.push_back(std::move(out));
  }
  for (const auto& l : path_links)
    for (const auto& child : l->getParent()->child_links)
      if (!on_chain.count(child->name)) checkOffChain(*child, path);
  for (const auto& child : tip->child_links) checkOffChain(*child, path);
  if (!options.flange_rpy_rad.isZero()) {
    const Eigen::Vector3d& rpy = options.flange_rpy_rad;
    Eigen::Isometry3d flange = Eigen::Isometry3d::Identity();
    flange.linear() = (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
                       Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
                          .toRotationMatrix();
    reframe(chain.links.back(), flange);
  }
  if (chain.dof() == 0) fail(path, "the chain from '" + base->name + "' to '" + tip->name + "' has no moving joint");
  return chain;
}

}  // namespace sim::detail
