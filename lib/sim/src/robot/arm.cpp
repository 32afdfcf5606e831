#include "arm.hpp"

#include "../bullet_convert.hpp"
#include "robot_spec.hpp"

namespace sim::detail {
namespace {

Eigen::Isometry3d basePose(const RobotSpec& robot) {
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  base.translation() = robot.base_position_m;
  base.linear() = Eigen::AngleAxisd(robot.base_yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return base;
}

const MaterialSpec& robotMaterial(const WorldSpec& spec) {
  return spec.materials.at(spec.robot->material.empty() ? spec.tool.material : spec.robot->material);
}

// The free flange of the same world with the tool on it, about the flange origin in flange axes: the flange
// box above the mount face, the tool below it (world_build.cpp builds the free flange so).
DesiredInertia freeFlangeInertia(const FlangeSpec& flange, const Payload& tool) {
  const Eigen::Vector3d size = flange.size_m;
  const double m = flange.mass_kg;
  Eigen::Matrix3d box = Eigen::Vector3d(size.y() * size.y() + size.z() * size.z(), size.x() * size.x() + size.z() * size.z(),
                                        size.x() * size.x() + size.y() * size.y()).asDiagonal();
  box *= m / 12.0;
  auto shifted = [](double mass, const Eigen::Matrix3d& about_com, const Eigen::Vector3d& r) {
    return Eigen::Matrix3d(about_com + mass * (r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose()));
  };
  DesiredInertia out;
  out.mass_kg = m + tool.mass_kg;
  out.inertia_kg_m2 = shifted(m, box, Eigen::Vector3d(0, 0, 0.5 * size.z())) + shifted(tool.mass_kg, tool.inertia_kg_m2, tool.com_m);
  return out;
}

}  // namespace

Arm::Arm(const WorldSpec& spec, const ContactLawSolver& laws, int material_index, ShapeStore& shapes)
    : chain_(spec.robot->chain ? *spec.robot->chain
                               : loadUrdfChain(spec.robot->urdf, chainOptions(*spec.robot))),
      base_(basePose(*spec.robot)),
      robot_(*spec.robot),
      impedance_(spec.impedance),
      gravity_(spec.gravity_m_per_s2),
      dt_s_(spec.dt_s),
      flange_(spec.flange),
      laws_(laws),
      multibody_(chain_, base_, material_index, robotMaterial(spec), spec.contact.margin_m, spec.dt_s, shapes),
      q_(Eigen::VectorXd::Zero(chain_.dof())),
      qd_(Eigen::VectorXd::Zero(chain_.dof())) {
  if (!robot_.home_joint_positions_rad.empty() && static_cast<int>(robot_.home_joint_positions_rad.size()) != chain_.dof())
    throw common::InputError({robot_.source, 0, 0, "home_joint_positions_rad"},
                             "expected " + std::to_string(chain_.dof()) + " values (the arm's joints), found " +
                                 std::to_string(robot_.home_joint_positions_rad.size()));
  model_ = std::make_unique<KdlModel>(chain_, Payload{}, base_.linear().transpose() * gravity_);
  controller_ = std::make_unique<ArmController>(*model_, chain_, robot_, impedance_, base_, dt_s_);
}

Arm::~Arm() = default;

std::unique_ptr<btDiscreteDynamicsWorld> Arm::makeWorld(btDispatcher* dispatcher, btBroadphaseInterface* broadphase,
                                                        btCollisionConfiguration* config) {
  solver_ = std::make_unique<ContactLawMultiBodySolver>(laws_);
  auto world = std::make_unique<btMultiBodyDynamicsWorld>(dispatcher, broadphase, solver_.get(), config);
  world_ = world.get();
  multibody_.addTo(*world_);
  return world;
}

void Arm::attachTool(btRigidBody* tool, const btTransform& flange_in_tool) {
  multibody_.attachTool(*world_, tool, flange_in_tool);
  Payload payload;
  payload.mass_kg = 1.0 / tool->getInvMass();
  payload.com_m = toEigen(flange_in_tool.inverse().getOrigin());
  payload.inertia_kg_m2 = toEigen(tool->getLocalInertia()).asDiagonal();
  // The controller's model now carries the tool; the world axes of the tool body are the flange's.
  controller_.reset();
  model_ = std::make_unique<KdlModel>(chain_, payload, base_.linear().transpose() * gravity_);
  controller_ = std::make_unique<ArmController>(*model_, chain_, robot_, impedance_, base_, dt_s_,
                                                freeFlangeInertia(flange_, payload));
}

void Arm::removeFromWorld() {
  if (world_) multibody_.removeFrom(*world_);
  world_ = nullptr;
}

bool Arm::reset(const Eigen::Isometry3d& flange_pose) {
  Eigen::VectorXd seed = Eigen::VectorXd::Zero(chain_.dof());
  for (int i = 0; i < seed.size() && i < static_cast<int>(robot_.home_joint_positions_rad.size()); ++i)
    seed[i] = robot_.home_joint_positions_rad[static_cast<std::size_t>(i)];
  Eigen::VectorXd q(chain_.dof());
  // From the home posture first; a flange turned about its axis may need the last joint turned too
  // (LMA then finds the same branch), so a quarter and a half turn of it are tried next.
  bool reached = false;
  for (const double turn : {0.0, 1.5707963267948966, -1.5707963267948966, 3.141592653589793}) {
    Eigen::VectorXd start = seed;
    start[start.size() - 1] += turn;
    if ((reached = model_->inverseKinematics(base_.inverse() * flange_pose, start, q) && withinLimits(q))) break;
  }
  if (!reached) return false;
  resetJoints(q);
  return true;
}

bool Arm::withinLimits(Eigen::VectorXd& q) const {
  int j = 0;
  for (const auto& link : chain_.links) {
    if (!link.moving()) continue;
    if (link.joint_type == JointType::continuous) {
      ++j;
      continue;
    }
    // LMA works on angles without limits: bring each revolute angle into its range if a turn does it.
    const double turn = 2.0 * 3.14159265358979323846;
    if (link.joint_type == JointType::revolute) {
      while (q[j] > link.upper && q[j] - turn >= link.lower) q[j] -= turn;
      while (q[j] < link.lower && q[j] + turn <= link.upper) q[j] += turn;
    }
    if (q[j] < link.lower - 1e-9 || q[j] > link.upper + 1e-9) return false;
    ++j;
  }
  return true;
}

void Arm::resetJoints(const Eigen::VectorXd& q) {
  multibody_.setState(q);
  multibody_.state(q_, qd_);
  controller_->reset();
}

void Arm::control(const Eigen::Isometry3d& target, const Wrench& feedforward, const Wrench& external_at_flange,
                  const Wrench& sensed) {
  multibody_.applyTorques(controller_->update(q_, qd_, target, feedforward, sensed));
  multibody_.applyFlangeWrench(external_at_flange);
}

void Arm::afterStep() {
  multibody_.limitVelocities();
  multibody_.updateKinematics();
  multibody_.state(q_, qd_);
}

}  // namespace sim::detail
