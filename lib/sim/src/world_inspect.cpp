// What a recorder or viewer reads of a live world: body poses and the contact forces of the last step.
#include "bullet_convert.hpp"
#include "world_impl.hpp"

namespace sim {

using detail::toEigen;

std::vector<std::string> World::bodyNames() const {
  const Impl& s = *impl_;
  std::vector<std::string> names{"table"};
  if (s.ring) names.emplace_back("ring");
  names.emplace_back("flange");
  names.emplace_back("tool");
  for (std::size_t i = 0; i < s.parts.size(); ++i) names.push_back("part" + std::to_string(i));
  return names;
}

void World::bodyPoses(std::vector<Eigen::Isometry3d>& out) const {
  const Impl& s = *impl_;
  out.resize(3 + (s.ring ? 1 : 0) + s.parts.size());
  std::size_t i = 0;
  out[i++] = toEigen(s.table->getWorldTransform());
  if (s.ring) out[i++] = toEigen(s.ring->getWorldTransform() * s.ring_to_body.inverse());
  out[i++] = toEigen(s.flange->getWorldTransform());
  out[i++] = toEigen(s.tool->getWorldTransform());
  for (const btRigidBody* part : s.parts) out[i++] = toEigen(part->getWorldTransform());
}

void World::appendContactForces(std::vector<ContactForce>& out) const {
  const Impl& s = *impl_;
  const double dt = s.spec.dt_s;
  for (int m = 0; m < s.dispatcher->getNumManifolds(); ++m) {
    const btPersistentManifold* manifold = s.dispatcher->getManifoldByIndexInternal(m);
    if (manifold->getBody0() != s.tool && manifold->getBody1() != s.tool) continue;
    for (int i = 0; i < manifold->getNumContacts(); ++i) {
      const btManifoldPoint& point = manifold->getContactPoint(i);
      if (point.getAppliedImpulse() <= 0) continue;
      out.push_back({toEigen(point.getPositionWorldOnB()),
                     toEigen(point.m_normalWorldOnB) * (point.getAppliedImpulse() / dt)});
    }
  }
}

}  // namespace sim
