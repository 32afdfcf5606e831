#pragma once
// The robot of a World with a `robot` key: URDF chain, Bullet multibody, KDL model and controller
// together, behind the few calls World::Impl makes. Private to lib/sim.
#include <memory>

#include "arm_controller.hpp"
#include "kdl_model.hpp"
#include "multibody_arm.hpp"

namespace sim::detail {

class Arm {
 public:
  /// Reads the URDF; `laws`: the world's contact laws (they must outlive the arm).
  Arm(const WorldSpec& spec, const ContactLawSolver& laws, int material_index, ShapeStore& shapes);
  ~Arm();
  Arm(const Arm&) = delete;
  Arm& operator=(const Arm&) = delete;

  /// The dynamics world for this arm (a btMultiBodyDynamicsWorld solved with the contact laws); the
  /// arm's multibody is in it.
  std::unique_ptr<btDiscreteDynamicsWorld> makeWorld(btDispatcher* dispatcher, btBroadphaseInterface* broadphase,
                                                     btCollisionConfiguration* config);
  /// Holds the tool on the flange and adds it to the controller's model as payload.
  void attachTool(btRigidBody* tool, const btTransform& flange_in_tool);
  void removeFromWorld();

  /// Puts the flange at `flange_pose` (world) at rest by inverse kinematics from the home posture.
  /// Returns false if the pose is out of reach or beyond a joint limit (the arm is left unchanged).
  bool reset(const Eigen::Isometry3d& flange_pose);
  void resetJoints(const Eigen::VectorXd& q);
  /// Joint torques for this step, plus an external wrench on the flange (world, at the flange origin).
  /// `sensed`: the wrist sensor's latest reading (world axes, about the flange origin, tool weight tared).
  void control(const Eigen::Isometry3d& target, const Wrench& feedforward, const Wrench& external_at_flange,
               const Wrench& sensed);
  /// The arm's Cartesian inertia at the flange origin (world axes), tool included.
  Eigen::Matrix<double, 6, 6> cartesianInertia() const { return controller_->cartesianInertia(q_); }
  /// After the physics step: speed limits, kinematics, state.
  void afterStep();

  Eigen::Isometry3d flangePose() const { return multibody_.flangePose(); }
  /// Frame of chain().links[link] (-1: chain().base), world.
  Eigen::Isometry3d linkPose(int link) const { return multibody_.linkPose(link); }
  Eigen::Matrix<double, 6, 1> flangeTwist() const { return controller_->flangeTwist(q_, qd_); }
  Wrench toolWrenchOnFlange() const { return multibody_.toolWrenchOnFlange(dt_s_); }
  const Eigen::VectorXd& jointPositions() const { return q_; }
  const Eigen::VectorXd& jointVelocities() const { return qd_; }
  const UrdfChain& chain() const { return chain_; }
  /// The base link frame, world (as the robot file places it).
  const Eigen::Isometry3d& baseFrame() const { return base_; }

 private:
  /// Brings revolute angles into their limits by whole turns where that suffices; false if any stays out.
  bool withinLimits(Eigen::VectorXd& q) const;

  UrdfChain chain_;
  Eigen::Isometry3d base_;
  RobotSpec robot_;
  ImpedanceSpec impedance_;
  Eigen::Vector3d gravity_;
  double dt_s_;
  FlangeSpec flange_;  ///< the free flange the operational-space law imitates
  const ContactLawSolver& laws_;
  MultibodyArm multibody_;
  std::unique_ptr<ContactLawMultiBodySolver> solver_;
  btMultiBodyDynamicsWorld* world_ = nullptr;
  std::unique_ptr<KdlModel> model_;  ///< with the tool as payload
  std::unique_ptr<ArmController> controller_;
  Eigen::VectorXd q_, qd_;
};

}  // namespace sim::detail
