// What a recorder or viewer reads of a live world: body poses, arm link shapes and the contact forces of
// the last step.
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include <stdexcept>

#include "bullet_convert.hpp"
#include "robot/arm.hpp"
#include "world_impl.hpp"

namespace sim {

using detail::toEigen;

namespace {

const std::string kLinkPrefix = "link:";

}  // namespace

std::vector<std::string> World::bodyNames() const {
  const Impl& s = *impl_;
  std::vector<std::string> names{"table"};
  if (s.arm) names.push_back(kLinkPrefix + s.arm->chain().base.name);
  if (s.ring) names.emplace_back("ring");
  if (s.flange) names.emplace_back("flange");
  names.emplace_back("tool");
  for (std::size_t i = 0; i < s.parts.size(); ++i) names.push_back("part" + std::to_string(i));
  if (s.arm)
    for (const auto& link : s.arm->chain().links) names.push_back(kLinkPrefix + link.name);
  return names;
}

std::size_t World::staticBodyCount() const { return impl_->arm ? 2 : 1; }

void World::bodyPoses(std::vector<Eigen::Isometry3d>& out) const {
  const Impl& s = *impl_;
  const int links = s.arm ? static_cast<int>(s.arm->chain().links.size()) : 0;
  out.resize(2 + (s.arm ? 1 : 0) + (s.ring ? 1 : 0) + (s.flange ? 1 : 0) + s.parts.size() +
             static_cast<std::size_t>(links));
  std::size_t i = 0;
  out[i++] = toEigen(s.table->getWorldTransform());
  if (s.arm) out[i++] = s.arm->linkPose(-1);
  if (s.ring) out[i++] = toEigen(s.ring->getWorldTransform() * s.ring_to_body.inverse());
  if (s.flange) out[i++] = toEigen(s.flange->getWorldTransform());
  out[i++] = toEigen(s.tool->getWorldTransform());
  for (const btRigidBody* part : s.parts) out[i++] = toEigen(part->getWorldTransform());
  for (int l = 0; l < links; ++l) out[i++] = s.arm->linkPose(l);
}

ArmChain World::armChain() const {
  const Impl& s = *impl_;
  ArmChain out;
  if (!s.arm) return out;
  const detail::UrdfChain& chain = s.arm->chain();
  out.base = kLinkPrefix + chain.base.name;
  out.base_pose = s.arm->baseFrame();
  std::string parent = out.base;
  int index = 0;
  for (const detail::ChainLink& link : chain.links) {
    ArmJoint j;
    j.name = link.joint_name;
    j.parent = parent;
    j.child = kLinkPrefix + link.name;
    j.origin = link.joint_origin;
    j.axis = link.axis;
    switch (link.joint_type) {
      case detail::JointType::fixed: j.type = ArmJoint::Type::fixed; break;
      case detail::JointType::revolute:
      case detail::JointType::continuous: j.type = ArmJoint::Type::revolute; break;
      case detail::JointType::prismatic: j.type = ArmJoint::Type::prismatic; break;
    }
    if (link.moving()) j.index = index++;
    parent = j.child;
    out.joints.push_back(std::move(j));
  }
  return out;
}

std::vector<ShapePrimitive> World::linkShapes(const std::string& name) const {
  const Impl& s = *impl_;
  if (s.arm && name.rfind(kLinkPrefix, 0) == 0) {
    const std::string link = name.substr(kLinkPrefix.size());
    const detail::UrdfChain& chain = s.arm->chain();
    if (chain.base.name == link) return chain.base.collisions;
    for (const auto& l : chain.links)
      if (l.name == link) return l.collisions;
  }
  throw std::invalid_argument("World::linkShapes: '" + name + "' is not an arm link of this world");
}

void World::appendContactForces(std::vector<ContactForce>& out) const {
  const Impl& s = *impl_;
  const double dt = s.spec.dt_s;
  const auto moving = [&s](const btCollisionObject* o) {
    return o == s.tool || o->getInternalType() == btCollisionObject::CO_FEATHERSTONE_LINK;
  };
  for (int m = 0; m < s.dispatcher->getNumManifolds(); ++m) {
    const btPersistentManifold* manifold = s.dispatcher->getManifoldByIndexInternal(m);
    if (!moving(manifold->getBody0()) && !moving(manifold->getBody1())) continue;
    for (int i = 0; i < manifold->getNumContacts(); ++i) {
      const btManifoldPoint& point = manifold->getContactPoint(i);
      if (point.getAppliedImpulse() <= 0) continue;
      out.push_back({toEigen(point.getPositionWorldOnB()),
                     toEigen(point.m_normalWorldOnB) * (point.getAppliedImpulse() / dt)});
    }
  }
}

}  // namespace sim
