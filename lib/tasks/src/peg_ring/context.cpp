#include "tasks/peg_ring/context.hpp"

#include <algorithm>
#include <stdexcept>

#include "tasks/peg_ring/ring_truth.hpp"
#include "tasks/peg_ring/sensing.hpp"

namespace tasks::peg_ring {

PegRingContext::PegRingContext(const PegRingSpec& spec, const sim::WorldSpec& world_spec, const Skills& skills,
                               Policy& policy)
    : spec_(spec),
      world_spec_(world_spec),
      skills_(skills),
      policy_(policy),
      filtered_(windowSamples(spec.sensing.filter_window_s, world_spec.dt_s)),
      guard_debounce_steps_(windowSamples(spec.sensing.debounce_s, world_spec.dt_s)) {
  if (!world_spec.ring) throw std::invalid_argument("peg-ring task: the world has no ring");
  ring_top_z_m_ = sim::nominalRingPose(world_spec).translation().z();
  for (const auto& d : spec.disturbances)
    if (d.type == DisturbanceSpec::Type::SensorDrift) drift_per_s_ += d.rate_per_s;
  observations_.reserve(static_cast<std::size_t>(spec.trials.max_attempts) + 1);
}

void PegRingContext::setWorld(std::unique_ptr<sim::World> world) {
  if (world_) time_offset_s_ += world_->time_s();
  world_ = std::move(world);
  tip_offset_m_ = world_->flangeToToolTip().translation();
  wrench_ = readSensor() - tare_;
  filtered_.clear();
  filtered_.push(wrench_);
}

void PegRingContext::beginTrial(TrialRecord* record, std::uint64_t robot_seed) {
  record_ = record;
  robot_rng_ = common::Random(robot_seed);
  flange_error_m_.setZero();
  observations_.clear();
  last_success_ = false;
  tare_.setZero();
  tare_sum_.setZero();
  tare_count_ = 0;
  tare_start_s_ = now();
  tare_ready_ = !(spec_.sensing.retare_s > 0);
  motion_.stop();
  descent_ = DescentState::Running;
  locate_ = LocateRun{};
}

void PegRingContext::endTrial() {
  run_time_offset_s_ += now();
  time_offset_s_ = -world_->time_s();  // the next trial's clock starts at 0 (a new world follows)
}

void PegRingContext::setGrasp(const Grasp& grasp) {
  grasp_offset_m_ << grasp.offset_m, 0.0;
  const Eigen::Vector3d tilt(grasp.tilt_rad.x(), grasp.tilt_rad.y(), 0.0);
  grasp_rotation_ = tilt.norm() > 0 ? Eigen::AngleAxisd(tilt.norm(), tilt.normalized()).toRotationMatrix()
                                    : Eigen::Matrix3d::Identity();
}

void PegRingContext::drawFlangeError() {
  const double sigma = spec_.robot.repeatability_m / 3.0;  // the datasheet's ± figure is the 3σ radius
  if (sigma <= 0) return;
  for (int i = 0; i < 3; ++i) flange_error_m_[i] = robot_rng_.normal(0.0, sigma);
}

Eigen::Isometry3d PegRingContext::flangeCommand(const Eigen::Vector3d& tip) const {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // tool pointing down, tilted by the grasp
  pose.linear() = grasp_rotation_;
  pose.translation() = tip - tip_offset_m_ + flange_error_m_ + grasp_offset_m_;
  return pose;
}

Eigen::Vector3d PegRingContext::commandedTip() const {
  return world_->commandedFlangePose().translation() - flange_error_m_ - grasp_offset_m_ + tip_offset_m_;
}

Eigen::Vector3d PegRingContext::measuredTip() const {
  return world_->flangePose().translation() - flange_error_m_ - grasp_offset_m_ + tip_offset_m_;
}

void PegRingContext::resetAbove(const Eigen::Vector2d& xy) {
  drawFlangeError();
  world_->resetFlange(flangeCommand(approachPoint(xy)));
}

Wrench PegRingContext::readSensor() const {
  Wrench w = world_->sensorWrench();
  if (!drift_per_s_.isZero()) w += drift_per_s_ * runTime();
  return w;
}

void PegRingContext::physicsStep() {
  const double dt = world_spec_.dt_s;
  if (motion_.active()) {
    const bool probing = locate_.phase == LocateRun::Phase::Probe || locate_.phase == LocateRun::Phase::Approach;
    const double guard_signal = probing ? locateGuardSignal() : forceMagnitude(filtered_.mean());
    world_->commandFlangePose(flangeCommand(motion_.step(dt, guard_signal)));
  }
  world_->step();
  ++steps_;
  const Wrench reading = readSensor();
  if (!tare_ready_) {
    tare_sum_ += reading;
    ++tare_count_;
    if (now() - tare_start_s_ >= spec_.sensing.retare_s - 1e-12) {
      tare_ = tare_sum_ / tare_count_;
      tare_ready_ = true;
    }
  }
  wrench_ = reading - tare_;
  filtered_.push(wrench_);
  if (recorder_ && recorder_->due(now())) recordFrame();
  if (locate_.phase != LocateRun::Phase::Idle) stepLocate();
  if (descent_ != DescentState::Running) return;
  // The flange's xy distance from its command (the robot's encoders against its own command), before contact.
  const double tracking_m =
      contact_time_s_ < 0
          ? (world_->flangePose().translation() - world_->commandedFlangePose().translation()).head<2>().norm()
          : 0.0;
  if (contact_time_s_ < 0) descent_tracking_m_ = std::max(descent_tracking_m_, tracking_m);
  const double t = now();
  if (contact_time_s_ < 0 && motion_.guardTripped()) {
    contact_time_s_ = t;
    contact_tracking_m_ = tracking_m;
    // Press with a defined force where the contact is, instead of the tracking lag of the motion.
    Eigen::Vector3d press = motion_.setPoint();
    press.z() = measuredTip().z() - spec_.motion.press_force_n / world_spec_.impedance.stiffness_n_per_m.z();
    // The ramp raises the force from the guard's to the press's; a set point already below the press point (a
    // fast landing's tracking lag) goes to it at once, as a ramp from there would hold the larger force longer.
    const bool ramp = spec_.motion.contact_approach.on() && motion_.setPoint().z() > press.z();
    motion_.rampTo(press, ramp ? spec_.motion.contact_approach.press_ramp_s : 0.0);
  }
  // Nothing touched down to the approach's end: the peg is in the hole; the skill finishes the descent.
  if (approaching_ && contact_time_s_ < 0 && motion_.finished()) startDescendSkill(motion_.setPoint());
  // Above the hole's floor with nothing touched: land on it as on the ring's top, at the approach's speed.
  if (to_floor_ && contact_time_s_ < 0 && motion_.finished()) {
    to_floor_ = false;
    motion_.startLinear(motion_.setPoint(), insertedGoal(), spec_.motion.contact_approach.speed_m_per_s,
                        spec_.sensing.contact_threshold_n, guard_debounce_steps_);
  }
  if (motion_end_s_ < 0 && contact_time_s_ < 0 && motion_.finished()) motion_end_s_ = t;
  const double hold = contact_time_s_ >= 0 ? contact_time_s_ : motion_end_s_;
  if (hold >= 0 && t >= hold + 0.5 * spec_.motion.settle_s) {
    average_sum_ += wrench_;
    ++average_count_;
  }
}

Eigen::Vector3d PegRingContext::approachPoint(const Eigen::Vector2d& xy) const {
  return {xy.x(), xy.y(), ring_top_z_m_ + spec_.motion.approach_height_m};
}


void PegRingContext::startTransfer() {
  active_skill_ = 1;
  const Eigen::Vector3d from = commandedTip();
  drawFlangeError();  // a new commanded point
  motion_.start(skills_.transfer, from, approachPoint(target_xy_m_), spec_.motion.transfer_duration_s,
                world_spec_.dt_s, spec_.motion.transfer_shape_scale);
}

void PegRingContext::startRetract() {
  active_skill_ = 3;
  const Eigen::Vector3d from = commandedTip();
  motion_.start(skills_.retract, from, approachPoint(from.head<2>()), spec_.motion.retract_duration_s,
                world_spec_.dt_s, spec_.motion.retract_shape_scale);
}

void PegRingContext::startDescent() {
  active_skill_ = 2;
  beginDescent(commandedTip());
}

Eigen::Vector3d PegRingContext::insertedGoal() const {
  return {target_xy_m_.x(), target_xy_m_.y(), ring_top_z_m_ - spec_.motion.insert_depth_m};
}

void PegRingContext::startDescendSkill(const Eigen::Vector3d& from) {
  Eigen::Vector3d goal = insertedGoal();
  double duration_s = spec_.motion.descend_duration_s;
  // In the hole (the approach ended untouched): the skill stops short of the floor, the nominal table top.
  to_floor_ = approaching_ && spec_.motion.contact_approach.above_floor_m > 0;
  if (to_floor_) goal.z() = std::max(goal.z(), world_spec_.table.top_z_m + spec_.motion.contact_approach.above_floor_m);
  if (approaching_) {
    // The skill covers what the contact approach left of the descent, at the skill's own pace.
    const double whole_m = spec_.motion.approach_height_m + spec_.motion.insert_depth_m;
    duration_s *= std::max(0.1, (from.z() - goal.z()) / whole_m);
  }
  approaching_ = false;
  motion_.start(skills_.descend, from, goal, duration_s, world_spec_.dt_s, spec_.motion.descend_shape_scale,
                spec_.sensing.contact_threshold_n, guard_debounce_steps_);
}

void PegRingContext::beginDescent(const Eigen::Vector3d& from) {
  const ContactApproachSpec& a = spec_.motion.contact_approach;
  const double approach_end_z_m = ring_top_z_m_ - a.below_top_m;
  approaching_ = a.on() && from.z() > approach_end_z_m;
  to_floor_ = false;
  if (approaching_) {
    // Speed-limited to where a contact can be (the nominal top, less what the ring's true pose may differ).
    motion_.startLinear(from, Eigen::Vector3d(target_xy_m_.x(), target_xy_m_.y(), approach_end_z_m), a.speed_m_per_s,
                        spec_.sensing.contact_threshold_n, guard_debounce_steps_);
  } else {
    startDescendSkill(from);
  }
  descent_start_s_ = now();
  contact_time_s_ = motion_end_s_ = -1;
  average_sum_.setZero();
  average_count_ = 0;
  descent_tracking_m_ = 0;
  contact_tracking_m_ = 0;
  decision_contact_ = false;
  descent_ = DescentState::Running;
}

DescentState PegRingContext::updateDescent() {
  if (descent_ != DescentState::Running) return descent_;
  const double t = now(), settle = spec_.motion.settle_s;
  const Wrench average = average_count_ > 0 ? Wrench(average_sum_ / average_count_) : filtered_.mean();
  if (contact_time_s_ >= 0 && t >= contact_time_s_ + settle) {
    if (!inContact(average, spec_.sensing)) {
      // The peg slipped off what it touched (an edge of the hole): descend again, guarded, on a new clock.
      beginDescent(motion_.setPoint());
      return descent_;
    }
    decision_wrench_ = average;
    decision_contact_ = true;
    descent_ = DescentState::ConcludedContact;
  } else if (motion_end_s_ >= 0 && t >= motion_end_s_ + settle) {
    decision_wrench_ = average;
    decision_contact_ = inContact(average, spec_.sensing);
    descent_ = decision_contact_ ? DescentState::ConcludedContact : DescentState::ConcludedNoContact;
  } else if (t - descent_start_s_ > spec_.motion.attempt_timeout_s) {
    decision_wrench_ = filtered_.mean();
    decision_contact_ = inContact(decision_wrench_, spec_.sensing);
    descent_ = decision_contact_ ? DescentState::ConcludedContact : DescentState::ConcludedNoContact;
  }
  return descent_;
}

bool PegRingContext::atApproachPoint() const {
  const Eigen::Vector3d tip = measuredTip(), goal = approachPoint(target_xy_m_);
  return (tip.head<2>() - goal.head<2>()).norm() < 3e-4 && std::abs(tip.z() - goal.z()) < 1e-3;
}

bool PegRingContext::concludeAttempt() {
  AttemptRecord a;
  a.point_m = target_xy_m_;
  a.wrench = decision_wrench_;
  a.contact = decision_contact_;
  a.wrench_distance_n = wrenchDistance(decision_wrench_, success_wrench_, spec_.sensing);
  const bool deep_enough = measuredTip().z() < ring_top_z_m_ - spec_.sensing.success_depth_m;
  const bool force_says = spec_.sensing.success_rule == SuccessRule::Depth ||
                          a.wrench_distance_n < spec_.sensing.success_threshold_n;
  // The start point of this insertion (its first attempt's point): the robot's belief of the hole.
  const Eigen::Vector2d belief = observations_.empty() ? target_xy_m_ : observations_.front().point_m;
  const bool over_fixture = spec_.sensing.success_max_offset_m <= 0 ||
                            (target_xy_m_ - belief).norm() <= spec_.sensing.success_max_offset_m;
  a.detected_success = decision_contact_ && force_says && over_fixture &&
                       (spec_.sensing.success_depth_m <= 0 || deep_enough);
  const RingTruth truth = ringTruth(world_->groundTruth(), *world_spec_.ring);  // logged, never decided on
  a.inserted = truth.inserted;
  a.insertion_depth_m = truth.insertion_depth_m;
  a.ring_center_m = truth.ring_pose.translation().head<2>();
  a.end_time_s = now();
  a.flange_error_m = flange_error_m_;
  if (const auto p = policy_.predictCorrection(decision_wrench_)) {
    a.has_prediction = true;
    a.prediction_m = *p;
  }
  const bool disturbed =
      spec_.sensing.disturbance_tracking_m > 0 && contact_tracking_m_ > spec_.sensing.disturbance_tracking_m;
  a.disturbed = disturbed;
  if (spec_.sensing.disturbance_tracking_m > 0) {
    a.tracking_max_m = descent_tracking_m_;
    a.tracking_at_contact_m = contact_tracking_m_;
  }
  observations_.push_back({target_xy_m_, decision_wrench_, disturbed});
  last_success_ = a.detected_success;
  if (record_) record_->attempt_log.push_back(a);
  return last_success_;
}

void PegRingContext::realign() {
  const Eigen::Vector2d next = policy_.nextPoint(observations_.back(), attempts());
  if (record_ && !record_->attempt_log.empty()) {
    record_->attempt_log.back().has_next = true;
    record_->attempt_log.back().next_point_m = next;
  }
  target_xy_m_ = next;
}

// --- locating the centre ----------------------------------------------------------------------------------
namespace {

const Eigen::Vector2d kProbeDirections[4] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};

}  // namespace

double PegRingContext::locateGuardSignal() const {
  // The sensor reads what the tool exerts on the flange: a wall ahead in direction d pushes the tool back, so
  // the reading along d is negative. Along d only, so the probe that leaves one wall is not stopped by the
  // press it is releasing.
  const Eigen::Vector3d f_world = world_->flangePose().linear() * (filtered_.mean() - locate_.zero).head<3>();
  return -f_world.head<2>().dot(kProbeDirections[locate_.probe]);
}

void PegRingContext::startLocateMove(const Eigen::Vector3d& goal, double speed_m_per_s, bool guarded) {
  const Eigen::Vector3d from = motion_.active() ? motion_.setPoint() : commandedTip();
  motion_.startLinear(from, goal, speed_m_per_s, guarded ? spec_.motion.locate.guard_force_n : 0.0,
                      guard_debounce_steps_);
  locate_.wait_from_s = -1;
}

void PegRingContext::startLocate() {
  const LocateSpec& l = spec_.motion.locate;
  locate_ = LocateRun{};
  locate_.phase = LocateRun::Phase::Lift;
  locate_.start_s = now();
  // Off what the peg rests on (the table under the hole), so the sideways moves feel the wall, not friction.
  const Eigen::Vector3d tip = measuredTip();
  startLocateMove({tip.x(), tip.y(), tip.z() + l.lift_m}, l.fast_speed_m_per_s, false);
}

void PegRingContext::stepLocate() {
  using Phase = LocateRun::Phase;
  const LocateSpec& l = spec_.motion.locate;
  LocateRun& L = locate_;
  const double t = now();
  const auto along = [&](int k, double length_m) {
    const Eigen::Vector2d d = kProbeDirections[k];
    return Eigen::Vector3d(motion_.setPoint() + length_m * Eigen::Vector3d(d.x(), d.y(), 0));
  };
  // The second move of an axis starts at one wall, the drawing's clearance away from the other: it covers
  // approach_m fast (guarded all the same), then probes slowly. The first move of an axis probes slowly from
  // the start: the wall may be right there.
  const auto startProbe = [&](int k) {
    L.probe = k;
    const bool approach = (k == 1 || k == 3) && l.approach_m > 0;
    L.phase = approach ? Phase::Approach : Phase::Probe;
    startLocateMove(along(k, approach ? l.approach_m : l.max_travel_m), approach ? l.fast_speed_m_per_s : l.speed_m_per_s,
                    true);
  };
  switch (L.phase) {
    case Phase::Lift:
    case Phase::Recentre:
      if (!motion_.finished()) return;
      if (L.wait_from_s < 0) L.wait_from_s = t;
      if (t < L.wait_from_s + l.settle_s) return;
      if (L.phase == Phase::Lift) {
        // The peg hangs free in the hole: what the sensor reads now is the zero of the wall forces (a local
        // re-tare, so the bias the sensor drifted by does not count against the small guard).
        L.zero = filtered_.mean();
        startProbe(0);
      } else if (L.probe == 1) {
        startProbe(2);
      } else {
        L.phase = Phase::Done;
        if (record_) record_->locate_time_s = t - L.start_s;
      }
      return;
    case Phase::Approach:
    case Phase::Probe:
      if (motion_.guardTripped()) {
        // At the wall: press it with a defined force (the same on every wall), as the descent presses down.
        const Eigen::Vector2d d = kProbeDirections[L.probe];
        Eigen::Vector3d press = motion_.setPoint();
        const Eigen::Vector3d& k = world_spec_.impedance.stiffness_n_per_m;
        press.head<2>() = measuredTip().head<2>() + d * (l.press_force_n / (L.probe < 2 ? k.x() : k.y()));
        motion_.holdAt(press);
        L.phase = Phase::Press;
        L.wait_from_s = t;
      } else if (motion_.finished() && L.phase == Phase::Approach) {
        L.phase = Phase::Probe;
        startLocateMove(along(L.probe, l.max_travel_m - l.approach_m), l.speed_m_per_s, true);
      } else if (motion_.finished()) {
        L.phase = Phase::Failed;  // no wall within max_travel_m: not where the robot thinks it is
        if (record_) record_->locate_time_s = t - L.start_s;
      }
      return;
    case Phase::Press: {
      if (t < L.wait_from_s + l.settle_s) return;
      const Eigen::Vector3d tip = measuredTip();
      L.wall_m[L.probe] = L.probe < 2 ? tip.x() : tip.y();
      if (L.probe == 0 || L.probe == 2) {
        startProbe(L.probe + 1);
        return;
      }
      L.phase = Phase::Recentre;
      Eigen::Vector3d goal = motion_.setPoint();
      if (L.probe == 1) {
        L.centre_m.x() = 0.5 * (L.wall_m[0] + L.wall_m[1]);
        goal.head<2>() = Eigen::Vector2d(L.centre_m.x(), tip.y());
      } else {
        L.centre_m.y() = 0.5 * (L.wall_m[2] + L.wall_m[3]);
        goal.head<2>() = L.centre_m;
      }
      startLocateMove(goal, l.fast_speed_m_per_s, false);
      return;
    }
    default:
      return;
  }
}

PegRingContext::LocateState PegRingContext::updateLocate() {
  using Phase = LocateRun::Phase;
  switch (locate_.phase) {
    case Phase::Idle:
      return LocateState::Off;
    case Phase::Done:
      if (!observations_.empty()) {
        observations_.back().located = true;
        observations_.back().located_centre_m = locate_.centre_m;
      }
      if (record_) {
        record_->located = true;
        record_->located_centre_m = locate_.centre_m;
      }
      return LocateState::Located;
    case Phase::Failed:
      if (record_) record_->locate_failed = true;
      return LocateState::Failed;
    default:
      return LocateState::Running;
  }
}

}  // namespace tasks::peg_ring
