// One physics step of a World: control, Bullet, health check, sensor.
#include <cmath>
#include <stdexcept>

#include "bullet_convert.hpp"
#include "impedance_law.hpp"
#include "robot/arm.hpp"
#include "world_impl.hpp"

namespace sim {
namespace {

using detail::toBt;
using detail::toEigen;

Eigen::Matrix3d worldInertia(const btRigidBody& body) {
  return toEigen(body.getInvInertiaTensorWorld()).inverse();
}

bool finite(const btVector3& v) { return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z()); }

}  // namespace

Eigen::Isometry3d World::Impl::flangePose() const {
  if (arm) return arm->flangePose();
  return toEigen(flange->getWorldTransform() * flange_frame_in_body);
}

Eigen::Vector3d World::Impl::flangeOriginVelocity() const {
  if (arm) return arm->flangeTwist().head<3>();
  const btVector3 origin = (flange->getWorldTransform() * flange_frame_in_body).getOrigin();
  return toEigen(flange->getVelocityInLocalPoint(origin - flange->getCenterOfMassPosition()));
}

template <class Add>
void World::Impl::forEachDisturbance(const Eigen::Vector3d& origin, const Eigen::Vector3d& velocity, double mass_kg,
                                     Add&& add) {
  for (auto& active : disturbances) {
    const Disturbance& d = active.d;
    if (time_s + 1e-12 < d.start_s || time_s >= d.start_s + d.duration_s) continue;
    if (d.kind == Disturbance::Kind::force) {
      add(d.force_n, d.torque_nm);
      continue;
    }
    if (!active.grab_point) active.grab_point = origin;
    const double ramp = d.duration_s > 0 ? std::min(1.0, (time_s - d.start_s) / d.duration_s) : 1.0;
    const double damping = 2.0 * std::sqrt(d.drag_stiffness_n_per_m * mass_kg);
    const Eigen::Vector3d hand = *active.grab_point + ramp * d.displacement_m;
    add(Eigen::Vector3d(d.drag_stiffness_n_per_m * (hand - origin) - damping * velocity), d.torque_nm);
  }
}

void World::Impl::applyArmControl() {
  // The hand's drag is damped as if it pulled flange link and tool alone (the arm behind them is
  // held by the impedance): the same rule as the free flange, with the tool's mass.
  const Eigen::Isometry3d pose = flangePose();
  Wrench external = Wrench::Zero();
  forEachDisturbance(pose.translation(), flangeOriginVelocity(), spec.tool.mass_kg,
                     [&](const Eigen::Vector3d& f, const Eigen::Vector3d& t) {
                       external.head<3>() += f;
                       external.tail<3>() += t;
                     });
  // What the wrist sensor read last, back in world axes and without the tool's weight: the contact wrench
  // the operational-space law feeds back (a controller knows its payload, so it tares even when the
  // sensor's own output does not).
  const Wrench reading = sensor.reading();
  const Eigen::Matrix3d r = pose.linear();
  Wrench sensed;
  sensed.head<3>() = r * reading.head<3>();
  sensed.tail<3>() = r * reading.tail<3>();
  if (!spec.sensor.tare) {
    const Eigen::Vector3d weight = spec.tool.mass_kg * spec.gravity_m_per_s2;
    sensed.head<3>() -= weight;
    sensed.tail<3>() -= (toEigen(tool->getCenterOfMassPosition()) - pose.translation()).cross(weight);
  }
  arm->control(target, feedforward, external, sensed);
}

void World::Impl::applyControl() {
  if (arm) {
    applyArmControl();
    return;
  }
  const double dt = spec.dt_s;
  const Eigen::Vector3d c_flange = toEigen(flange->getCenterOfMassPosition());
  const Eigen::Vector3d c_tool = toEigen(tool->getCenterOfMassPosition());
  const Eigen::Isometry3d pose = flangePose();
  const Eigen::Vector3d origin = pose.translation();
  const double m_f = spec.flange.mass_kg, m_t = spec.tool.mass_kg;
  const Eigen::Vector3d r_tool = c_tool - c_flange;
  const Eigen::Matrix3d inertia_flange = worldInertia(*flange);
  const Eigen::Matrix3d inertia_all =
      inertia_flange + worldInertia(*tool) +
      m_t * (r_tool.squaredNorm() * Eigen::Matrix3d::Identity() - r_tool * r_tool.transpose());

  const detail::FlangeState state{pose, flangeOriginVelocity(), toEigen(flange->getAngularVelocity()), m_f + m_t,
                                  inertia_all};
  const detail::Impulse impedance = detail::impedanceImpulse(spec.impedance, target, state, dt);

  // Everything else as a wrench about the flange's centre of mass.
  Eigen::Vector3d force = Eigen::Vector3d::Zero(), torque = Eigen::Vector3d::Zero();
  auto addAtPoint = [&](const Eigen::Vector3d& f, const Eigen::Vector3d& t, const Eigen::Vector3d& point) {
    force += f;
    torque += t + (point - c_flange).cross(f);
  };
  if (spec.impedance.gravity_compensation) {
    addAtPoint(-m_f * spec.gravity_m_per_s2, Eigen::Vector3d::Zero(), c_flange);
    addAtPoint(-m_t * spec.gravity_m_per_s2, Eigen::Vector3d::Zero(), c_tool);
  }
  addAtPoint(feedforward.head<3>(), feedforward.tail<3>(), origin);
  forEachDisturbance(origin, state.velocity_m_per_s, m_f + m_t,
                     [&](const Eigen::Vector3d& f, const Eigen::Vector3d& t) { addAtPoint(f, t, origin); });

  // Applied as a velocity change of the flange: a torque given to Bullet through applyTorque is lost
  // in its friction setup (docs/architecture.md), a velocity change is not. The joint passes it on to the tool.
  const Eigen::Vector3d lin_impulse = impedance.linear_n_s + dt * force;
  const Eigen::Vector3d ang_impulse =
      impedance.angular_nm_s + (origin - c_flange).cross(impedance.linear_n_s) + dt * torque;
  flange->setLinearVelocity(flange->getLinearVelocity() + toBt(Eigen::Vector3d(lin_impulse / m_f)));
  flange->setAngularVelocity(flange->getAngularVelocity() +
                             toBt(Eigen::Vector3d(inertia_flange.inverse() * ang_impulse)));
}

Wrench World::Impl::trueSensorWrench() const {
  // Joint feedback: the wrench the tool exerts on the flange, world frame, torque about the flange
  // COM. Moved to the sensor origin, tared for the tool's weight, rotated into the sensor frame.
  // On the arm: the impulses of the flange-tool joint, already about the flange origin.
  const Eigen::Isometry3d sensor_pose = flangePose();
  const Eigen::Vector3d p = sensor_pose.translation();
  const Eigen::Vector3d c_tool = toEigen(tool->getCenterOfMassPosition());
  Eigen::Vector3d f, t;
  if (arm) {
    const Wrench joint = arm->toolWrenchOnFlange();
    f = joint.head<3>();
    t = joint.tail<3>();
  } else {
    const Eigen::Vector3d c_flange = toEigen(flange->getCenterOfMassPosition());
    f = toEigen(feedback.m_appliedForceBodyA);
    t = toEigen(feedback.m_appliedTorqueBodyA) + (c_flange - p).cross(f);
  }
  const Eigen::Vector3d weight =
      spec.sensor.tare ? Eigen::Vector3d(spec.tool.mass_kg * spec.gravity_m_per_s2) : Eigen::Vector3d::Zero();
  const Eigen::Matrix3d rt = sensor_pose.linear().transpose();
  Wrench w;
  w.head<3>() = rt * (f - weight);
  w.tail<3>() = rt * (t - (c_tool - p).cross(weight));
  return w;
}

void World::Impl::checkHealth() {
  for (const auto& body : bodies) {
    if (body->getInvMass() == 0) continue;
    const btVector3& x = body->getCenterOfMassPosition();
    if (!finite(x) || !finite(body->getLinearVelocity()) || !finite(body->getAngularVelocity()))
      throw PhysicsError(time_s, "a body's state is not finite");
    if (body->getLinearVelocity().length() > spec.safety.max_speed_m_per_s)
      throw PhysicsError(time_s, "a body moves at " + std::to_string(body->getLinearVelocity().length()) +
                                     " m/s (safety.max_speed_m_per_s)");
    if (x.length() > spec.safety.max_distance_m)
      throw PhysicsError(time_s, "a body flew off (safety.max_distance_m)");
  }
  if (arm) {
    const Eigen::Matrix<double, 6, 1> twist = arm->flangeTwist();
    if (!twist.allFinite() || !arm->jointPositions().allFinite()) throw PhysicsError(time_s, "the arm's state is not finite");
    if (twist.head<3>().norm() > spec.safety.max_speed_m_per_s)
      throw PhysicsError(time_s, "the flange moves at " + std::to_string(twist.head<3>().norm()) +
                                     " m/s (safety.max_speed_m_per_s)");
  }
  max_penetration_m = 0;
  tool_in_contact = false;
  for (int m = 0; m < dispatcher->getNumManifolds(); ++m) {
    const btPersistentManifold* manifold = dispatcher->getManifoldByIndexInternal(m);
    const bool touches_tool = manifold->getBody0() == tool || manifold->getBody1() == tool;
    for (int i = 0; i < manifold->getNumContacts(); ++i) {
      const btManifoldPoint& point = manifold->getContactPoint(i);
      max_penetration_m = std::max(max_penetration_m, -point.getDistance());
      if (touches_tool && point.getAppliedImpulse() > 0) tool_in_contact = true;
    }
  }
  if (max_penetration_m > spec.safety.max_penetration_m)
    throw PhysicsError(time_s, "penetration of " + std::to_string(max_penetration_m * 1e3) +
                                   " mm (safety.max_penetration_m)");
}

World::World(const WorldSpec& spec, std::uint64_t seed) : impl_(std::make_unique<Impl>(spec, seed)) {}
World::~World() = default;
World::World(World&&) noexcept = default;
World& World::operator=(World&&) noexcept = default;

void World::step() {
  Impl& s = *impl_;
  s.applyControl();
  s.feedback = btJointFeedback();  // Bullet accumulates into it
  s.world->stepSimulation(s.spec.dt_s, 0, s.spec.dt_s);
  if (s.arm) s.arm->afterStep();
  ++s.steps;
  s.time_s = static_cast<double>(s.steps) * s.spec.dt_s;
  s.checkHealth();
  s.true_wrench = s.trueSensorWrench();
  s.sensor.offer(s.time_s, s.true_wrench);
  if (s.camera) s.camera->offer(*s.world, s.time_s);
}

double World::time_s() const { return impl_->time_s; }
long long World::stepCount() const { return impl_->steps; }
const WorldSpec& World::spec() const { return impl_->spec; }
void World::commandFlangePose(const Eigen::Isometry3d& target) { impl_->target = target; }
void World::commandFeedforward(const Wrench& wrench_world) { impl_->feedforward = wrench_world; }
Eigen::Isometry3d World::commandedFlangePose() const { return impl_->target; }
Eigen::Isometry3d World::flangePose() const { return impl_->flangePose(); }
Eigen::Isometry3d World::flangeToToolTip() const { return impl_->flange_to_tip; }

Eigen::Isometry3d World::toolTipPose() const {
  return toEigen(impl_->tool->getWorldTransform() * impl_->flange_frame_in_tool) * impl_->flange_to_tip;
}

Eigen::Matrix<double, 6, 6> World::flangeCartesianInertia() const {
  const Impl& s = *impl_;
  if (s.arm) return s.arm->cartesianInertia();
  const Eigen::Vector3d r_tool = toEigen(s.tool->getCenterOfMassPosition()) - toEigen(s.flange->getCenterOfMassPosition());
  const double m_t = s.spec.tool.mass_kg;
  Eigen::Matrix<double, 6, 6> out = Eigen::Matrix<double, 6, 6>::Zero();
  out.topLeftCorner<3, 3>() = (s.spec.flange.mass_kg + m_t) * Eigen::Matrix3d::Identity();
  out.bottomRightCorner<3, 3>() = worldInertia(*s.flange) + worldInertia(*s.tool) +
                                  m_t * (r_tool.squaredNorm() * Eigen::Matrix3d::Identity() - r_tool * r_tool.transpose());
  return out;
}

Eigen::Matrix<double, 6, 1> World::flangeTwist() const {
  Eigen::Matrix<double, 6, 1> twist;
  if (impl_->arm) return impl_->arm->flangeTwist();
  twist << impl_->flangeOriginVelocity(), toEigen(impl_->flange->getAngularVelocity());
  return twist;
}

const DepthImage* World::depthImage() const { return impl_->camera ? &impl_->camera->image() : nullptr; }
double World::cameraWall_s() const { return impl_->camera ? impl_->camera->renderWall_s() : 0.0; }

Wrench World::sensorWrench() const { return impl_->sensor.reading(); }
Wrench World::trueSensorWrench() const { return impl_->true_wrench; }
void World::addDisturbance(const Disturbance& d) { impl_->disturbances.push_back({d, std::nullopt}); }

void World::resetFlange(const Eigen::Isometry3d& flange_pose) {
  Impl& s = *impl_;
  if (s.arm && !s.arm->reset(flange_pose))
    throw PhysicsError(s.time_s, "resetFlange: the pose is out of the arm's reach or beyond a joint limit");
  s.placeTool(flange_pose);
  s.target = flange_pose;
  s.feedforward.setZero();
}

Eigen::VectorXd World::jointPositions() const {
  return impl_->arm ? impl_->arm->jointPositions() : Eigen::VectorXd();
}

void World::jointPositions(Eigen::VectorXd& out) const {
  if (impl_->arm) {
    out = impl_->arm->jointPositions();
  } else {
    out.resize(0);
  }
}

void World::resetJointPositions(const Eigen::VectorXd& q) {
  Impl& s = *impl_;
  if (!s.arm || q.size() != s.arm->jointPositions().size())
    throw std::invalid_argument("resetJointPositions: the world has no arm with " + std::to_string(q.size()) + " joints");
  s.arm->resetJoints(q);
  s.placeTool(s.arm->flangePose());
  s.target = s.arm->flangePose();
  s.feedforward.setZero();
}

void World::Impl::placeTool(const Eigen::Isometry3d& flange_pose) {
  const btTransform frame = toBt(flange_pose);
  for (auto [body, in_body] : {std::pair{flange, flange_frame_in_body}, std::pair{tool, flange_frame_in_tool}}) {
    if (!body) continue;  // the arm's flange is a link, placed by the arm
    const btTransform pose = frame * in_body.inverse();
    body->setWorldTransform(pose);
    body->setInterpolationWorldTransform(pose);
    body->setLinearVelocity(btVector3(0, 0, 0));
    body->setAngularVelocity(btVector3(0, 0, 0));
    body->setInterpolationLinearVelocity(btVector3(0, 0, 0));
    body->setInterpolationAngularVelocity(btVector3(0, 0, 0));
    body->clearForces();
  }
  if (camera) {  // its latest frame shows the flange where it is now
    world->updateAabbs();  // the teleported bodies' boxes, which the ray casts use
    camera->retake(*world, time_s);
  }
}

GroundTruth World::groundTruth() const {
  GroundTruth truth;
  truth.body_names = bodyNames();
  bodyPoses(truth.body_poses);
  truth.tool_tip_pose = toolTipPose();
  truth.tool_in_contact = impl_->tool_in_contact;
  truth.max_penetration_m = impl_->max_penetration_m;
  return truth;
}

bool World::toolInContact() const { return impl_->tool_in_contact; }

const Eigen::Isometry3d& GroundTruth::pose(const std::string& name) const {
  for (std::size_t i = 0; i < body_names.size(); ++i)
    if (body_names[i] == name) return body_poses[i];
  throw std::invalid_argument("the world has no body '" + name + "'");
}

std::vector<Eigen::Vector3d> GroundTruth::positions(const std::string& prefix) const {
  std::vector<Eigen::Vector3d> out;
  for (std::size_t i = 0; i < body_names.size(); ++i) {
    const std::string& n = body_names[i];
    if (n.size() > prefix.size() && n.compare(0, prefix.size(), prefix) == 0 &&
        n.find_first_not_of("0123456789", prefix.size()) == std::string::npos)
      out.push_back(body_poses[i].translation());
  }
  return out;
}

}  // namespace sim
