#pragma once
// The live state behind sim::World: Bullet objects plus controller, sensor and disturbance state.
#include <btBulletDynamicsCommon.h>

#include <memory>
#include <optional>
#include <vector>

#include "common/random.hpp"
#include "contact_law.hpp"
#include "depth_camera.hpp"
#include "face_on_box_collision.hpp"
#include "ft_sensor_model.hpp"
#include "ring_collision.hpp"
#include "shapes.hpp"
#include "sim/world.hpp"

namespace sim {
namespace detail {
class Arm;
}

struct World::Impl {
  Impl(const WorldSpec& spec, std::uint64_t seed);
  ~Impl();
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;

  void build();
  void buildRing(common::Random& rng);
  void buildParts(common::Random& rng);
  void buildFlangeAndTool();
  btCollisionShape* makeToolShape(double& tool_height_m);
  void buildArmAndTool();  ///< robot worlds: the tool on the arm's flange link
  btRigidBody* addBody(btCollisionShape* shape, double mass_kg, const btTransform& pose,
                       const std::string& material, const btVector3* inertia = nullptr);

  void applyControl();
  void updateSensor();
  void checkHealth();
  Eigen::Isometry3d flangePose() const;
  Eigen::Vector3d flangeOriginVelocity() const;
  Wrench trueSensorWrench() const;
  /// Calls add(force, torque) for each disturbance active now, at the flange origin.
  template <class Add>
  void forEachDisturbance(const Eigen::Vector3d& origin, const Eigen::Vector3d& velocity, double mass_kg, Add&& add);
  void applyArmControl();
  void placeTool(const Eigen::Isometry3d& flange_pose);  ///< flange body (if any) and tool at rest

  WorldSpec spec;
  std::uint64_t seed;
  double time_s = 0;
  long long steps = 0;

  // Declaration order is destruction order reversed: the dynamics world goes first, while the
  // bodies, broadphase and dispatcher it refers to are still alive; the ring's collision create
  // functions (and the prisms their algorithms read) outlive all of them.
  std::vector<std::unique_ptr<detail::RingCollisionCreateFunc>> ring_collision;
  std::vector<std::unique_ptr<detail::FaceOnBoxCreateFunc>> face_on_box;
  std::unique_ptr<btDefaultCollisionConfiguration> config;
  std::unique_ptr<btCollisionDispatcher> dispatcher;
  std::unique_ptr<btBroadphaseInterface> broadphase;
  std::unique_ptr<detail::ContactLawSolver> solver;
  detail::ShapeStore shapes;
  std::vector<std::unique_ptr<btRigidBody>> bodies;
  std::unique_ptr<btTypedConstraint> sensor_joint;
  btJointFeedback feedback;
  std::unique_ptr<detail::Arm> arm;  ///< robot worlds only; then `flange` is null
  std::unique_ptr<btDiscreteDynamicsWorld> world;
  std::vector<std::string> material_names;

  btRigidBody* table = nullptr;
  btRigidBody* ring = nullptr;
  btTransform ring_to_body;
  btRigidBody* flange = nullptr;
  btRigidBody* tool = nullptr;
  std::vector<btRigidBody*> parts;
  btTransform flange_frame_in_body;  ///< flange frame (mount face) in the flange body frame
  btTransform flange_frame_in_tool;  ///< the same point in the tool body frame
  Eigen::Isometry3d flange_to_tip = Eigen::Isometry3d::Identity();

  Eigen::Isometry3d target = Eigen::Isometry3d::Identity();
  Wrench feedforward = Wrench::Zero();
  struct ActiveDisturbance {
    Disturbance d;
    std::optional<Eigen::Vector3d> grab_point;  ///< drag: flange position when grabbed
  };
  std::vector<ActiveDisturbance> disturbances;
  detail::FtSensorModel sensor;
  std::optional<detail::DepthCamera> camera;
  Wrench true_wrench = Wrench::Zero();
  double max_penetration_m = 0;
  bool tool_in_contact = false;
};

}  // namespace sim
