#pragma once
// The public face of lib/sim: a live world built from a WorldSpec. It knows no task (the tasks compute
// "inserted" or "part in zone" from the generic ground truth). No Bullet type appears in this header.
#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "sim/arm_chain.hpp"
#include "sim/depth_image.hpp"
#include "sim/physics_error.hpp"
#include "sim/shape_primitive.hpp"
#include "sim/world_spec.hpp"

namespace sim {

using Wrench = Eigen::Matrix<double, 6, 1>;  ///< force (N) then torque (N·m)

/// Ground truth of the scene, the same for every world: each body's true pose and the contact state. For
/// evaluation and logging only: a policy must never read it. What a task needs to know (is the peg in the
/// hole, which parts lie in the end zone) the task computes from it.
struct GroundTruth {
  std::vector<std::string> body_names;        ///< as World::bodyNames()
  std::vector<Eigen::Isometry3d> body_poses;  ///< as World::bodyPoses(): world frame, one per name
  Eigen::Isometry3d tool_tip_pose = Eigen::Isometry3d::Identity();  ///< the tool tip's true pose
  bool tool_in_contact = false;     ///< the tool touches anything but the flange (penetration > 0)
  double max_penetration_m = 0;     ///< deepest contact in the scene this step

  /// The pose of the body `name`. Throws std::invalid_argument when the world has no such body.
  const Eigen::Isometry3d& pose(const std::string& name) const;
  /// The positions of the bodies named `prefix` and a number ("part": part0, part1, ...), in body order.
  std::vector<Eigen::Vector3d> positions(const std::string& prefix) const;
};

/// An external load on the flange over a time window (a human push, a drag), in the world frame.
/// `force`: force_n and torque_nm act at the flange-frame origin for the whole window.
/// `drag`: a hand grabs the flange at `start_s` and pulls it along a straight line to
/// `displacement_m` away from where it was grabbed (linear ramp over the window), through a stiff
/// spring (drag_stiffness_n_per_m, critically damped), then lets go.
struct Disturbance {
  enum class Kind { force, drag };
  double start_s = 0;
  double duration_s = 0;
  Eigen::Vector3d force_n = Eigen::Vector3d::Zero();
  Eigen::Vector3d torque_nm = Eigen::Vector3d::Zero();
  Kind kind = Kind::force;
  Eigen::Vector3d displacement_m = Eigen::Vector3d::Zero();
  double drag_stiffness_n_per_m = 20000;
};

/// One contact point of the last step and the normal force the solver applied there (impulse / dt along
/// Bullet's normal on B, i.e. the push on body A), world frame. For logs and viewers.
struct ContactForce {
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d force_n = Eigen::Vector3d::Zero();
};

/// Live state of one world built from a WorldSpec. Owns the Bullet objects. Not copyable.
class World {
 public:
  World(const WorldSpec& spec, std::uint64_t seed);
  ~World();
  World(World&&) noexcept;
  World& operator=(World&&) noexcept;
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  /// One physics step of spec().dt_s: impedance law, disturbances, Bullet step, sensor sampling.
  /// Throws sim::PhysicsError on a blow-up (NaN, deep penetration, bodies flying off).
  void step();
  double time_s() const;
  const WorldSpec& spec() const;

  /// Impedance set point of the flange (world frame) and an optional feed-forward wrench.
  void commandFlangePose(const Eigen::Isometry3d& target);
  void commandFeedforward(const Wrench& wrench_world);
  /// Moves flange and tool rigidly to `flange_pose` at rest and sets it as the set point (a reset between
  /// attempts; the rest of the scene is untouched). Clears the feed-forward wrench. A camera takes its
  /// frame again (the next frame number, same time), so its latest image shows the flange where it is now.
  void resetFlange(const Eigen::Isometry3d& flange_pose);
  /// Fixed transform from the flange frame to the tool tip (peg tip or wiper-pad bottom centre).
  Eigen::Isometry3d flangeToToolTip() const;
  Eigen::Isometry3d commandedFlangePose() const;
  Eigen::Isometry3d flangePose() const;
  Eigen::Isometry3d toolTipPose() const;  ///< peg tip or wiper centre
  Eigen::Matrix<double, 6, 1> flangeTwist() const;  ///< linear (m/s) then angular (rad/s), world frame
  /// The inertia a contact meets at the flange, world axes, force then torque rows: on an arm its Cartesian
  /// inertia (J M⁻¹ Jᵀ)⁻¹ at the flange origin, tool included (what the controller shapes, not what it
  /// achieves); on the free flange the rigid mass and inertia of flange and tool (about the flange's COM).
  Eigen::Matrix<double, 6, 6> flangeCartesianInertia() const;

  /// The F/T sensor's latest sample: sensor frame, tared, with the configured noise/bias/filter.
  Wrench sensorWrench() const;

  /// The depth camera's latest frame (world key `camera`, taken at its rate during step(); frame 0 when
  /// the world is built); nullptr if the world has no camera.
  const DepthImage* depthImage() const;
  /// Wall-clock seconds spent taking camera frames so far (the camera's share of a run's time).
  double cameraWall_s() const;

  void addDisturbance(const Disturbance& d);
  /// The true (noise-free, unfiltered, tared) wrench at the sensor, sensor frame: for tests and logs.
  Wrench trueSensorWrench() const;
  long long stepCount() const;

  GroundTruth groundTruth() const;
  /// Whether the tool touches anything but the flange (GroundTruth::tool_in_contact, without the poses).
  bool toolInContact() const;

  /// Robot worlds (spec().robot): the arm's joint positions (rad or m, URDF chain order); empty for
  /// the free flange.
  Eigen::VectorXd jointPositions() const;
  /// The same into `out` (resized once, then allocation-free: for per-frame recorders).
  void jointPositions(Eigen::VectorXd& out) const;
  /// Robot worlds: the arm's chain from its base link to its flange link (every "link:" body after the base),
  /// from which armLinkPoses(armChain(), jointPositions()) gives the links' bodyPoses(); no joints for the
  /// free flange.
  ArmChain armChain() const;
  /// Robot worlds: puts the arm at rest at `q` (tool with it) and makes that flange pose the set point.
  /// Throws std::invalid_argument without an arm or for a wrong size.
  void resetJointPositions(const Eigen::VectorXd& q);
  /// The bodies a viewer draws, in the order bodyPoses() reports them: first the ones that never move,
  /// "table" and in robot worlds the arm's base "link:<base link>" (staticBodyCount() of them), then
  /// "ring" (when the world has one), "flange" (free-flange worlds), "tool", "part0", "part1"... (tabletop
  /// worlds) and the arm's other links "link:<URDF link>" in chain order, flange link last.
  std::vector<std::string> bodyNames() const;
  std::size_t staticBodyCount() const;
  /// Each body's pose, world frame, into `out` (resized once, then allocation-free): the centre of its box
  /// or cylinder (axis z) shape; the ring's is its true pose (the hole's top-face centre, as GroundTruth);
  /// an arm link's is its URDF link frame.
  void bodyPoses(std::vector<Eigen::Isometry3d>& out) const;
  /// Robot worlds: the collision primitives of the "link:" body `name` (link frame); empty for a link
  /// without collision geometry. Throws std::invalid_argument for a name that is not an arm link.
  std::vector<ShapePrimitive> linkShapes(const std::string& name) const;
  /// The tool's and the arm links' contact points with a positive normal impulse in the last step,
  /// appended to `out` (the ring's and parts' resting contacts with the table are left out: they carry
  /// their weight, nothing more).
  void appendContactForces(std::vector<ContactForce>& out) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace sim
