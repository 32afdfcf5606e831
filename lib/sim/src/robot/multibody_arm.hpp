#pragma once
// The arm as a Bullet Featherstone multibody (btMultiBody, fixed base): one multibody link per URDF
// link of the chain (fixed joints included), joint limits as btMultiBodyJointLimitConstraint, Coulomb
// friction as a zero-velocity btMultiBodyJointMotor whose impulse is capped at friction·h (Bullet's
// own velocity-level friction), viscous damping as a joint torque, link colliders from the URDF's
// primitives. The tool is a rigid body held on the flange link by a btMultiBodyFixedConstraint,
// whose impulses are the wrist F/T sensor's wrench. Private to lib/sim.
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyFixedConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include <memory>
#include <vector>

#include "../contact_law.hpp"
#include "../shapes.hpp"
#include "sim/world.hpp"
#include "urdf_chain.hpp"

namespace sim::detail {

/// btMultiBodyConstraintSolver with the world's contact laws applied to every manifold point first
/// (the multibody world calls solveMultiBodyGroup, never ContactLawSolver::solveGroup).
class ContactLawMultiBodySolver : public btMultiBodyConstraintSolver {
 public:
  explicit ContactLawMultiBodySolver(const ContactLawSolver& laws) : laws_(laws) {}
  void solveMultiBodyGroup(btCollisionObject** bodies, int numBodies, btPersistentManifold** manifolds,
                           int numManifolds, btTypedConstraint** constraints, int numConstraints,
                           btMultiBodyConstraint** mbConstraints, int numMbConstraints, const btContactSolverInfo& info,
                           btIDebugDraw* debugDrawer, btDispatcher* dispatcher) override;

 private:
  const ContactLawSolver& laws_;
};

class MultibodyArm {
 public:
  /// `material_index`: the colliders' user index for the contact laws; dt_s: the physics step (friction).
  /// Throws common::InputError if the flange link's inertia is not diagonal in its frame (the tool
  /// joint needs the flange link's body axes to be its frame's).
  MultibodyArm(const UrdfChain& chain, const Eigen::Isometry3d& base_pose, int material_index,
               const MaterialSpec& material, double margin_m, double dt_s, ShapeStore& shapes);
  ~MultibodyArm();
  MultibodyArm(const MultibodyArm&) = delete;
  MultibodyArm& operator=(const MultibodyArm&) = delete;

  void addTo(btMultiBodyDynamicsWorld& world);
  /// Removes everything this arm added; safe to call when addTo was not.
  void removeFrom(btMultiBodyDynamicsWorld& world);
  /// Holds `tool` on the flange link; `flange_in_tool`: the flange frame in the tool's body frame.
  void attachTool(btMultiBodyDynamicsWorld& world, btRigidBody* tool, const btTransform& flange_in_tool);

  int dof() const { return static_cast<int>(moving_.size()); }
  void state(Eigen::VectorXd& q, Eigen::VectorXd& qd) const;
  /// Puts the arm at rest at q and refreshes link and collider transforms.
  void setState(const Eigen::VectorXd& q);
  /// Applies τ (clipped by nothing: the controller clips) plus the joints' viscous damping −d q̇.
  void applyTorques(const Eigen::VectorXd& tau);
  /// An external wrench on the flange link (world axes, torque about the flange origin), this step.
  void applyFlangeWrench(const Wrench& w);
  /// Drives' speed limits: joint speeds beyond <limit velocity> are clipped to it (after each step).
  void limitVelocities();
  /// Refreshes the cached link transforms after a step.
  void updateKinematics();
  /// The flange link frame, world (valid after updateKinematics or setState).
  Eigen::Isometry3d flangePose() const;
  /// Link `link`'s frame, world (-1: the base; valid like flangePose).
  Eigen::Isometry3d linkPose(int link) const;
  /// The wrench the tool exerted on the flange over the last step of length dt_s: world axes,
  /// torque about the flange origin.
  Wrench toolWrenchOnFlange(double dt_s) const;

 private:
  /// The link frame in its multibody body frame (COM, principal axes); -1: the base.
  btTransform linkFrameInBody(int link) const { return body_from_link_[static_cast<std::size_t>(link) + 1]; }

  std::unique_ptr<btMultiBody> body_;
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders_;
  std::vector<std::unique_ptr<btMultiBodyConstraint>> constraints_;
  std::unique_ptr<btMultiBodyFixedConstraint> tool_joint_;
  std::vector<btTransform> body_from_link_;  ///< per link, base first: maps link-frame coordinates to body (COM, principal) coordinates
  std::vector<int> moving_;                  ///< multibody link index of each DoF
  std::vector<double> damping_, max_velocity_;
  int flange_link_ = 0;
  btAlignedObjectArray<btQuaternion> scratch_rot_;
  btAlignedObjectArray<btVector3> scratch_pos_;
};

}  // namespace sim::detail
