#include "multibody_arm.hpp"

#include <BulletDynamics/Featherstone/btMultiBodyJointLimitConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointMotor.h>

#include <Eigen/Eigenvalues>
#include <cmath>

#include "../bullet_convert.hpp"
#include "common/input_error.hpp"
#include "mesh_shape.hpp"

namespace sim::detail {
namespace {

// The body frame of a link: at its COM, along its principal axes (Bullet wants a diagonal inertia).
Eigen::Isometry3d principalFrame(const ChainLink& link, Eigen::Vector3d& moments) {
  Eigen::Isometry3d frame = Eigen::Isometry3d::Identity();
  frame.translation() = link.com_m;
  moments = link.inertia_kg_m2.diagonal();
  const Eigen::Matrix3d& i = link.inertia_kg_m2;
  if ((i - Eigen::Matrix3d(i.diagonal().asDiagonal())).cwiseAbs().maxCoeff() <= 1e-12 * std::max(1e-300, i.norm()))
    return frame;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(i);
  Eigen::Matrix3d axes = eigen.eigenvectors();
  if (axes.determinant() < 0) axes.col(2) *= -1;
  frame.linear() = axes;
  moments = eigen.eigenvalues();
  return frame;
}

btCollisionShape* makePrimitive(const CollisionPrimitive& c, double margin, ShapeStore& shapes) {
  switch (c.kind) {
    case CollisionPrimitive::Kind::box: return makeBox(c.box_size_m, margin, shapes);
    case CollisionPrimitive::Kind::cylinder: {
      auto* cylinder = shapes.make<btCylinderShapeZ>(btVector3(c.radius_m, c.radius_m, 0.5 * c.length_m));
      cylinder->setMargin(margin);
      return cylinder;
    }
    case CollisionPrimitive::Kind::sphere: return shapes.make<btSphereShape>(c.radius_m);
    case CollisionPrimitive::Kind::capsule: return shapes.make<btCapsuleShapeZ>(c.radius_m, c.length_m);
    case CollisionPrimitive::Kind::convex: return makeHullShape(c.hull_vertices_m, margin, shapes);
  }
  return nullptr;
}

}  // namespace

void ContactLawMultiBodySolver::solveMultiBodyGroup(btCollisionObject** bodies, int numBodies,
                                                    btPersistentManifold** manifolds, int numManifolds,
                                                    btTypedConstraint** constraints, int numConstraints,
                                                    btMultiBodyConstraint** mbConstraints, int numMbConstraints,
                                                    const btContactSolverInfo& info, btIDebugDraw* debugDrawer,
                                                    btDispatcher* dispatcher) {
  laws_.applyLaws(manifolds, numManifolds, info);
  btMultiBodyConstraintSolver::solveMultiBodyGroup(bodies, numBodies, manifolds, numManifolds, constraints,
                                                   numConstraints, mbConstraints, numMbConstraints, info, debugDrawer,
                                                   dispatcher);
}

MultibodyArm::MultibodyArm(const UrdfChain& chain, const Eigen::Isometry3d& base_pose, int material_index,
                           const MaterialSpec& material, double margin_m, double dt_s, ShapeStore& shapes) {
  const int n_links = static_cast<int>(chain.links.size());
  flange_link_ = n_links - 1;
  Eigen::Vector3d moments;
  std::vector<Eigen::Isometry3d> body_in_link;  // base first
  std::vector<Eigen::Vector3d> principal;
  for (int l = -1; l < n_links; ++l) {
    const ChainLink& link = l < 0 ? chain.base : chain.links[static_cast<std::size_t>(l)];
    body_in_link.push_back(principalFrame(link, moments));
    principal.push_back(moments);
  }
  if (!body_in_link.back().linear().isIdentity(1e-12))
    throw common::InputError({chain.source, 0, 0, ""}, "<link name=\"" + chain.links.back().name +
                                                           "\">: the flange link's inertia must be diagonal in its frame");
  for (const auto& f : body_in_link) body_from_link_.push_back(toBt(Eigen::Isometry3d(f.inverse())));

  body_ = std::make_unique<btMultiBody>(n_links, std::max(chain.base.mass_kg, 1.0), toBt(principal[0]), true, false);
  body_->setBaseWorldTransform(toBt(Eigen::Isometry3d(base_pose * body_in_link[0])));
  for (int l = 0; l < n_links; ++l) {
    const ChainLink& link = chain.links[static_cast<std::size_t>(l)];
    const Eigen::Isometry3d in_a = body_in_link[static_cast<std::size_t>(l)].inverse() * link.joint_origin;
    const Eigen::Isometry3d in_b = body_in_link[static_cast<std::size_t>(l) + 1].inverse();
    btQuaternion parent_to_this;
    toBt(Eigen::Matrix3d(in_b.linear() * in_a.linear().transpose())).getRotation(parent_to_this);
    const btVector3 axis = toBt(Eigen::Vector3d(in_b.linear() * link.axis));
    const btVector3 parent_com_to_pivot = toBt(Eigen::Vector3d(in_a.translation()));
    const btVector3 pivot_to_com = toBt(Eigen::Vector3d(-in_b.translation()));
    const btVector3 inertia = toBt(principal[static_cast<std::size_t>(l) + 1]);
    switch (link.joint_type) {
      case JointType::fixed:
        body_->setupFixed(l, link.mass_kg, inertia, l - 1, parent_to_this, parent_com_to_pivot, pivot_to_com);
        break;
      case JointType::prismatic:
        body_->setupPrismatic(l, link.mass_kg, inertia, l - 1, parent_to_this, axis, parent_com_to_pivot, pivot_to_com, true);
        break;
      case JointType::revolute:
      case JointType::continuous:
        body_->setupRevolute(l, link.mass_kg, inertia, l - 1, parent_to_this, axis, parent_com_to_pivot, pivot_to_com, true);
        break;
    }
    if (!link.moving()) continue;
    moving_.push_back(l);
    damping_.push_back(link.damping);
    max_velocity_.push_back(link.max_velocity);
    if (link.joint_type != JointType::continuous && link.upper < 1e29) {
      auto limit = std::make_unique<btMultiBodyJointLimitConstraint>(body_.get(), l, link.lower, link.upper);
      limit->setMaxAppliedImpulse(1e6);  // a hard stop, not a weak spring
      constraints_.push_back(std::move(limit));
    }
    if (link.friction > 0)
      constraints_.push_back(std::make_unique<btMultiBodyJointMotor>(body_.get(), l, 0.0, link.friction * dt_s));
  }
  body_->finalizeMultiDof();
  // Bullet's defaults damp every multibody (0.04); the URDF's <dynamics> is the only damping here.
  body_->setLinearDamping(0);
  body_->setAngularDamping(0);
  body_->setHasSelfCollision(false);
  body_->setUseGyroTerm(true);
  body_->setMaxAppliedImpulse(1e6);

  for (int l = -1; l < n_links; ++l) {
    const ChainLink& link = l < 0 ? chain.base : chain.links[static_cast<std::size_t>(l)];
    if (link.collisions.empty()) continue;
    auto* compound = shapes.make<btCompoundShape>(true, static_cast<int>(link.collisions.size()));
    for (const auto& c : link.collisions)
      compound->addChildShape(body_from_link_[static_cast<std::size_t>(l) + 1] * toBt(c.origin),
                              makePrimitive(c, margin_m, shapes));
    auto collider = std::make_unique<btMultiBodyLinkCollider>(body_.get(), l);
    collider->setCollisionShape(compound);
    collider->setUserIndex(material_index);
    collider->setFriction(material.friction);
    collider->setRestitution(material.restitution);
    collider->setContactProcessingThreshold(0.0);
    if (l < 0) {
      body_->setBaseCollider(collider.get());
    } else {
      body_->getLink(l).m_collider = collider.get();
    }
    colliders_.push_back(std::move(collider));
  }
  Eigen::VectorXd q0 = Eigen::VectorXd::Zero(dof());
  setState(q0);
}

MultibodyArm::~MultibodyArm() = default;

void MultibodyArm::addTo(btMultiBodyDynamicsWorld& world) {
  world.addMultiBody(body_.get());
  for (auto& collider : colliders_) {
    const bool base = collider->m_link < 0;
    if (base) collider->setCollisionFlags(collider->getCollisionFlags() | btCollisionObject::CF_STATIC_OBJECT);
    const int group = base ? btBroadphaseProxy::StaticFilter : btBroadphaseProxy::DefaultFilter;
    const int mask = base ? btBroadphaseProxy::AllFilter ^ btBroadphaseProxy::StaticFilter : btBroadphaseProxy::AllFilter;
    world.addCollisionObject(collider.get(), group, mask);
  }
  for (auto& c : constraints_) world.addMultiBodyConstraint(c.get());
}

void MultibodyArm::removeFrom(btMultiBodyDynamicsWorld& world) {
  if (tool_joint_) world.removeMultiBodyConstraint(tool_joint_.get());
  for (auto& c : constraints_) world.removeMultiBodyConstraint(c.get());
  for (auto& collider : colliders_) world.removeCollisionObject(collider.get());
  world.removeMultiBody(body_.get());
}

void MultibodyArm::attachTool(btMultiBodyDynamicsWorld& world, btRigidBody* tool, const btTransform& flange_in_tool) {
  const btTransform flange_in_body = linkFrameInBody(flange_link_);
  tool_joint_ = std::make_unique<btMultiBodyFixedConstraint>(body_.get(), flange_link_, tool, flange_in_body.getOrigin(),
                                                             flange_in_tool.getOrigin(), btMatrix3x3::getIdentity(),
                                                             btMatrix3x3::getIdentity());
  tool_joint_->setMaxAppliedImpulse(1e6);
  world.addMultiBodyConstraint(tool_joint_.get());
  // The tool sits on the flange face: arm-tool contacts would fight the joint.
  for (auto& collider : colliders_) {
    tool->setIgnoreCollisionCheck(collider.get(), true);
    collider->setIgnoreCollisionCheck(tool, true);
  }
}

void MultibodyArm::state(Eigen::VectorXd& q, Eigen::VectorXd& qd) const {
  for (int i = 0; i < dof(); ++i) {
    q[i] = body_->getJointPos(moving_[static_cast<std::size_t>(i)]);
    qd[i] = body_->getJointVel(moving_[static_cast<std::size_t>(i)]);
  }
}

void MultibodyArm::setState(const Eigen::VectorXd& q) {
  for (int i = 0; i < dof(); ++i) {
    body_->setJointPos(moving_[static_cast<std::size_t>(i)], q[i]);
    body_->setJointVel(moving_[static_cast<std::size_t>(i)], 0.0);
  }
  body_->clearForcesAndTorques();
  body_->clearConstraintForces();
  updateKinematics();
}

void MultibodyArm::updateKinematics() {
  body_->forwardKinematics(scratch_rot_, scratch_pos_);
  body_->updateCollisionObjectWorldTransforms(scratch_rot_, scratch_pos_);
}

void MultibodyArm::applyTorques(const Eigen::VectorXd& tau) {
  body_->clearForcesAndTorques();
  for (int i = 0; i < dof(); ++i) {
    const int link = moving_[static_cast<std::size_t>(i)];
    body_->addJointTorque(link, tau[i] - damping_[static_cast<std::size_t>(i)] * body_->getJointVel(link));
  }
}

void MultibodyArm::applyFlangeWrench(const Wrench& w) {
  if (w.isZero()) return;
  const btVector3 com = body_->getLink(flange_link_).m_cachedWorldTransform.getOrigin();
  const Eigen::Vector3d lever = flangePose().translation() - toEigen(com);
  body_->addLinkForce(flange_link_, toBt(Eigen::Vector3d(w.head<3>())));
  body_->addLinkTorque(flange_link_, toBt(Eigen::Vector3d(w.tail<3>() + lever.cross(w.head<3>()))));
}

void MultibodyArm::limitVelocities() {
  for (int i = 0; i < dof(); ++i) {
    const int link = moving_[static_cast<std::size_t>(i)];
    const double v = body_->getJointVel(link), v_max = max_velocity_[static_cast<std::size_t>(i)];
    if (std::abs(v) > v_max) body_->setJointVel(link, std::copysign(v_max, v));
  }
}

Eigen::Isometry3d MultibodyArm::flangePose() const { return linkPose(flange_link_); }

Eigen::Isometry3d MultibodyArm::linkPose(int link) const {
  if (link < 0) return toEigen(body_->getBaseWorldTransform() * linkFrameInBody(-1));
  return toEigen(body_->getLink(link).m_cachedWorldTransform * linkFrameInBody(link));
}

Wrench MultibodyArm::toolWrenchOnFlange(double dt_s) const {
  Wrench w = Wrench::Zero();
  if (!tool_joint_) return w;
  auto* joint = tool_joint_.get();
  const Eigen::Matrix3d axes = flangePose().linear();  // the angular rows' axes (frameInA = identity)
  for (int i = 0; i < 3; ++i) {
    w[i] = joint->getAppliedImpulse(i) / dt_s;
    w.tail<3>() += axes.col(i) * (joint->getAppliedImpulse(3 + i) / dt_s);
  }
  return w;
}

}  // namespace sim::detail
