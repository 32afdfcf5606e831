#include "tasks/wiping/wiping_controller.hpp"

#include <algorithm>
#include <cmath>

namespace tasks::wiping {
namespace {

Eigen::VectorXd point(const dmp::SkillSpec& skill, const Eigen::Vector3d& p) {
  return skill.dimension() == 2 ? Eigen::VectorXd(p.head<2>()) : Eigen::VectorXd(p);
}

dmp::RolloutOptions options(const Eigen::VectorXd& start, const Eigen::VectorXd& goal, double tau_s, double c,
                            double dt_s) {
  dmp::RolloutOptions o;
  o.start = start;
  o.goal = goal;
  o.tau_s = tau_s;
  o.scale_c = c;
  o.variant = dmp::Variant::modified;  // the paper's eq. 13: s_g L(b, c) R_g f
  o.dt_s = dt_s;
  return o;
}

}  // namespace

double WipingStats::forceRmsError_n() const {
  return force_samples > 0 ? std::sqrt(force_sq_error_sum / static_cast<double>(force_samples)) : 0.0;
}

double WipingStats::disturbedForceRmsError_n() const {
  return disturbed_force_samples > 0
             ? std::sqrt(disturbed_force_sq_error_sum / static_cast<double>(disturbed_force_samples))
             : 0.0;
}

double padYawFor(const SweepFrame& frame, const sim::World& world) {
  const double yaw = frame.padYaw_rad();
  const sim::ArmChain chain = world.armChain();
  const auto& robot = world.spec().robot;
  if (!robot || chain.joints.empty() || robot->home_joint_positions_rad.empty()) return yaw;
  const std::vector<double>& home = robot->home_joint_positions_rad;
  std::vector<Eigen::Isometry3d> links;
  sim::armLinkPoses(chain, Eigen::Map<const Eigen::VectorXd>(home.data(), static_cast<Eigen::Index>(home.size())), links);
  // The flange's x axis in the table plane at home, and the pad's flange x axis for `yaw` (the flange turns with
  // the pad about z).
  const Eigen::Matrix3d flange_at_home = links.back().linear();
  const Eigen::Matrix3d pad_to_flange = world.flangeToToolTip().linear().transpose();
  const Eigen::Vector3d home_x = flange_at_home.col(0);
  const Eigen::Vector3d pad_x =
      (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix() * pad_to_flange).col(0);
  const double pi = 3.14159265358979323846;
  return home_x.head<2>().dot(pad_x.head<2>()) >= 0 ? yaw : (yaw > 0 ? yaw - pi : yaw + pi);
}

double normalForce_n(const Eigen::Isometry3d& sensor_pose, const sim::Wrench& sensor_wrench) {
  return (sensor_pose.linear() * sensor_wrench.head<3>()).z();
}

struct WipingController::Move {
  Move(const dmp::SkillSpec& s, const dmp::RolloutOptions& o, int number, const Eigen::Vector3d& g)
      : skill(&s), rollout(s, o), skill_number(number), goal_m(g) {}
  const dmp::SkillSpec* skill;
  dmp::Rollout rollout;
  int skill_number;
  Eigen::Vector3d goal_m;
  double speed_m_per_s = 0, height_scale = 1;
  double ended_s = -1;  // when the DMP finished (the pad may still be settling)
};

struct WipingController::Stroke {
  enum class Phase { approach, lift, shift, press, done };
  Stroke(const dmp::SkillSpec& s, const dmp::RolloutOptions& o, const ForceSpec& f, double min_depth_m)
      : rollout(s, o), force(f, min_depth_m), measured(Eigen::VectorXd::Zero(s.dimension())) {}
  dmp::Rollout rollout;
  NormalForceController force;
  Eigen::VectorXd measured;  // pad position for phase stopping, with the reference's height
  Eigen::Vector2d start_xy_m, end_xy_m;
  Eigen::Vector2d reference_xy_m;  // the track point commanded: the DMP's position + catch-up offset
  Eigen::Vector2d catchup_xy_m = Eigen::Vector2d::Zero();  // landing point behind the DMP, shrinks to 0
  Phase phase = Phase::approach;
  double depth_m = 0;  // set point below the table top during the approach
  double contact_s = -1;
  double object_top_m = 0;               // relanding: the top of the object landed on (world z)
  Eigen::Vector2d relanding_xy_m{0, 0};  // relanding: where the reference moves to
  int relandings = 0;
  bool paused = false;
};

WipingController::WipingController(const WipingSetup& setup, sim::World& world)
    : setup_(setup), world_(&world) {
  pad_rotation_ = Eigen::AngleAxisd(setup_.pad_yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  hold_pad_m_ = padPosition_m();
  stats_.recoveries.reserve(64);
}

WipingController::~WipingController() = default;

Eigen::Vector3d WipingController::padPosition_m() const { return world_->toolTipPose().translation(); }

double WipingController::padSpeed_m_per_s() const {
  const Eigen::Matrix<double, 6, 1> twist = world_->flangeTwist();
  const Eigen::Vector3d lever = padPosition_m() - world_->flangePose().translation();
  return (twist.head<3>() + twist.tail<3>().cross(lever)).norm();
}

double WipingController::trueNormalForce_n() const {
  return normalForce_n(world_->flangePose(), world_->trueSensorWrench());
}

void WipingController::command(const Eigen::Vector3d& pad_m, double pressing_force_n) {
  Eigen::Isometry3d pad = Eigen::Isometry3d::Identity();
  pad.linear() = pad_rotation_;
  pad.translation() = pad_m;
  world_->commandFlangePose(pad * world_->flangeToToolTip().inverse());
  sim::Wrench ff = sim::Wrench::Zero();
  ff[2] = -pressing_force_n;
  world_->commandFeedforward(ff);
}

void WipingController::hold() {
  move_.reset();
  if (move_status_ == SkillStatus::Running) move_status_ = SkillStatus::Idle;
  hold_pad_m_ = padPosition_m();
  active_skill_ = 0;
}

void WipingController::startMove(const dmp::SkillSpec& skill, int skill_number, const Eigen::Vector3d& goal_m,
                                 double speed, double height_scale) {
  const Eigen::Vector3d from = padPosition_m();
  const double tau = std::max(setup_.motion.min_duration_s, (goal_m - from).norm() / speed);
  dmp::RolloutOptions o = options(point(skill, from), point(skill, goal_m), tau, height_scale, world_->spec().dt_s);
  o.upright_rotation = skill_number == 1 && setup_.motion.upright_transfer && skill.dimension() == 3;
  const double max_speed = setup_.motion.transfer_max_speed_m_per_s;
  if (skill_number == 1 && max_speed > 0) {
    // A DMP's path does not depend on tau and its speed scales as 1/tau: one rollout gives the stretch
    // (allocates, once per transfer).
    const dmp::Trajectory path = dmp::rolloutTrajectory(skill, o);
    const double peak = path.velocity.colwise().norm().maxCoeff();
    if (peak > max_speed) o.tau_s *= peak / max_speed;
  }
  move_ = std::make_unique<Move>(skill, o, skill_number, goal_m);
  move_->speed_m_per_s = speed;
  move_->height_scale = height_scale;
  move_status_ = SkillStatus::Running;
  active_skill_ = skill_number;
}

void WipingController::startTransfer(const Eigen::Vector2d& stroke_start_xy_m) {
  ++stats_.skill_starts[0];
  const Eigen::Vector3d goal(stroke_start_xy_m.x(), stroke_start_xy_m.y(),
                             setup_.scene.table_top_z_m + setup_.motion.hover_height_m);
  startMove(*setup_.skill1, 1, goal, setup_.motion.transfer_speed_m_per_s, setup_.motion.transfer_height_scale);
}

void WipingController::startLeave() {
  ++stats_.skill_starts[1];
  Eigen::Vector3d goal = padPosition_m();
  goal.z() = setup_.scene.table_top_z_m + setup_.motion.hover_height_m;
  startMove(*setup_.skill2, 2, goal, setup_.motion.retreat_speed_m_per_s, 1.0);
}

void WipingController::startReturnToTrack(const std::vector<Eigen::Vector3d>& parts_m) {
  ++stats_.skill_starts[1];
  Eigen::Vector2d xy = padPosition_m().head<2>();
  if (stroke_) {
    xy = freeLanding(stroke_->reference_xy_m, parts_m);
    stroke_->catchup_xy_m += xy - stroke_->reference_xy_m;
    stroke_->reference_xy_m = xy;
  }
  const Eigen::Vector3d goal(xy.x(), xy.y(), setup_.scene.table_top_z_m + setup_.motion.hover_height_m);
  startMove(*setup_.skill2, 2, goal, setup_.motion.retreat_speed_m_per_s, 1.0);
}

Eigen::Vector2d WipingController::freeLanding(const Eigen::Vector2d& xy_m,
                                              const std::vector<Eigen::Vector3d>& parts_m) const {
  const Eigen::Vector2d d = stroke_->end_xy_m - stroke_->start_xy_m;
  const Eigen::Vector2d u = d.normalized(), w(-u.y(), u.x());
  const SceneGeometry& g = setup_.scene;
  const double r = 0.5 * std::sqrt(2.0) * g.part_size_m + 0.003;
  auto blocked = [&](const Eigen::Vector2d& c) {
    for (const auto& p : parts_m) {
      if (!onTable(g, p)) continue;
      const Eigen::Vector2d q = p.head<2>() - c;
      if (std::abs(q.dot(u)) < 0.5 * g.pad_depth_m + r && std::abs(q.dot(w)) < 0.5 * g.pad_width_m + r) return true;
    }
    return false;
  };
  const double behind_start = (xy_m - stroke_->start_xy_m).dot(u);
  Eigen::Vector2d c = xy_m;
  for (double back = 0; back <= std::max(0.0, behind_start) && blocked(c); back += 0.005) c = xy_m - back * u;
  return c;
}

void WipingController::startStroke(const Eigen::Vector2d& start_xy_m, const Eigen::Vector2d& end_xy_m) {
  ++stats_.skill_starts[2];
  move_.reset();
  move_status_ = SkillStatus::Idle;
  active_skill_ = 3;
  stroke_status_ = SkillStatus::Running;
  const double top = setup_.scene.table_top_z_m;
  const bool same = stroke_ && (stroke_->start_xy_m - start_xy_m).norm() < 1e-9 &&
                    (stroke_->end_xy_m - end_xy_m).norm() < 1e-9 && stroke_->phase != Stroke::Phase::done;
  if (!same) {
    const Eigen::Vector3d a(start_xy_m.x(), start_xy_m.y(), top), b(end_xy_m.x(), end_xy_m.y(), top);
    const double tau = std::max(setup_.motion.min_duration_s, (b - a).norm() / setup_.motion.stroke_speed_m_per_s);
    dmp::RolloutOptions o = options(point(*setup_.skill3, a), point(*setup_.skill3, b), tau, 1.0, world_->spec().dt_s);
    o.phase_stop_gain_per_m2 = setup_.motion.stroke_phase_stop_gain_per_m2;
    stroke_ = std::make_unique<Stroke>(*setup_.skill3, o, setup_.force, -setup_.motion.hover_height_m - 0.05);
    stroke_->start_xy_m = start_xy_m;
    stroke_->end_xy_m = end_xy_m;
    stroke_->reference_xy_m = start_xy_m;
    stroke_->catchup_xy_m.setZero();
    ++stats_.strokes_started;
  }
  stroke_->paused = false;
  stroke_->phase = Stroke::Phase::approach;
  // The set point starts at the pad's height and descends; for a resumed stroke at its paused point.
  stroke_->depth_m = top - padPosition_m().z();
}

void WipingController::pauseStroke() {
  if (!stroke_ || stroke_->paused || stroke_->phase == Stroke::Phase::done) return;
  stroke_->paused = true;
  stroke_status_ = SkillStatus::Idle;
  RecoveryRecord r;
  r.detected_s = world_->time_s();
  r.max_deviation_m = trackDeviation_m();
  stats_.recoveries.push_back(r);
  open_recovery_ = stats_.recoveries.size() - 1;
  hold();
}

double WipingController::trackDeviation_m() const {
  if (!stroke_ || stroke_->phase == Stroke::Phase::done) return 0.0;
  return (padPosition_m().head<2>() - stroke_->reference_xy_m).norm();
}

double WipingController::strokeProgress() const {
  if (!stroke_) return 0.0;
  const Eigen::Vector2d d = stroke_->end_xy_m - stroke_->start_xy_m;
  return (stroke_->reference_xy_m - stroke_->start_xy_m).dot(d) / d.squaredNorm();
}

bool WipingController::strokePressing() const {
  return stroke_ && !stroke_->paused && stroke_->phase == Stroke::Phase::press && active_skill_ == 3;
}

void WipingController::step() {
  if (stroke_) {
    const double deviation = trackDeviation_m();
    stats_.max_deviation_m = std::max(stats_.max_deviation_m, deviation);
    if (open_recovery_) {
      auto& r = stats_.recoveries[*open_recovery_];
      r.max_deviation_m = std::max(r.max_deviation_m, deviation);
    }
  }
  if (move_) return stepMove();
  if (stroke_ && active_skill_ == 3) return stepStroke();
  command(hold_pad_m_, 0.0);
}

void WipingController::stepMove() {
  Move& m = *move_;
  const double dt = world_->spec().dt_s;
  const Eigen::Vector3d pad = padPosition_m();
  if (m.skill_number == 2 && m.ended_s < 0 &&
      (pad - Eigen::Vector3d(m.rollout.position().head<3>())).norm() > 2.0 * setup_.recovery.deviation_threshold_m) {
    // Still dragged: start over from where the hand holds the pad (rare: allocation is acceptable here).
    ++stats_.skill2_replans;
    const Eigen::Vector3d goal = m.goal_m;
    const auto& skill = *m.skill;
    const double speed = m.speed_m_per_s, scale = m.height_scale;
    startMove(skill, 2, goal, speed, scale);
    return command(pad, 0.0);
  }
  if (!m.rollout.done()) m.rollout.step(dt);
  command(m.rollout.position().head<3>(), 0.0);
  if (!m.rollout.done()) return;
  if (m.ended_s < 0) m.ended_s = world_->time_s();
  if ((pad - m.goal_m).norm() <= setup_.motion.arrive_tolerance_m &&
      (setup_.motion.arrive_speed_m_per_s <= 0 || padSpeed_m_per_s() <= setup_.motion.arrive_speed_m_per_s)) {
    move_status_ = SkillStatus::Success;
    if (m.skill_number == 2 && open_recovery_) stats_.recoveries[*open_recovery_].returned_s = world_->time_s();
    hold_pad_m_ = m.goal_m;
    move_.reset();
    active_skill_ = 0;
  } else if (world_->time_s() - m.ended_s > setup_.motion.settle_timeout_s) {
    move_status_ = SkillStatus::Failure;
    hold();
  }
}

void WipingController::landed() {
  Stroke& s = *stroke_;
  const double top = setup_.scene.table_top_z_m;
  const double above_m = padPosition_m().z() - top;
  const double limit_m = setup_.force.max_landing_height_m;
  // At most a few per stroke: a pad that keeps meeting objects wipes on (the old behaviour) rather than walk away.
  constexpr int kMaxRelandings = 3;
  if (limit_m > 0 && above_m > limit_m && s.relandings < kMaxRelandings) {
    // The object lies somewhere under the pad's footprint: back by the pad's depth and a part's half diagonal
    // (with freeLanding's 3 mm) clears it wherever it is. The track's direction is the stroke's.
    const SceneGeometry& g = setup_.scene;
    const Eigen::Vector2d u = (s.end_xy_m - s.start_xy_m).normalized();
    const double back_m = g.pad_depth_m + 0.5 * std::sqrt(2.0) * g.part_size_m + 0.003;
    const Eigen::Vector2d xy = s.reference_xy_m - back_m * u;
    const double half_m = 0.5 * std::max(g.pad_width_m, g.pad_depth_m);
    const bool on_table = (xy.array() - half_m >= g.table_min_m.array()).all() &&
                          (xy.array() + half_m <= g.table_max_m.array()).all();
    if (on_table) {
      ++s.relandings;
      ++stats_.relandings;
      s.object_top_m = padPosition_m().z();
      s.relanding_xy_m = xy;
      s.phase = Stroke::Phase::lift;
      return;
    }
  }
  s.phase = Stroke::Phase::press;
  s.force.reset(s.depth_m);
  s.contact_s = world_->time_s();
  if (open_recovery_) {
    stats_.recoveries[*open_recovery_].resumed_s = world_->time_s();
    open_recovery_.reset();
  }
}

void WipingController::stepRelanding() {
  Stroke& s = *stroke_;
  const double dt = world_->spec().dt_s, top = setup_.scene.table_top_z_m;
  // Clear of the object by the slow zone, so that the move back neither drags nor tips it.
  const double clear_z_m = s.object_top_m + std::max(setup_.motion.slow_zone_m, 0.005);
  if (s.phase == Stroke::Phase::lift) {
    s.depth_m = top - (clear_z_m + 0.005);  // the set point a little above the clearance: the pad gets there
    if (padPosition_m().z() >= clear_z_m) s.phase = Stroke::Phase::shift;
  } else {
    // Back along the track at the stroke's speed, then the approach descends from this height again.
    const Eigen::Vector2d gap = s.relanding_xy_m - s.reference_xy_m;
    const double step_m = setup_.motion.stroke_speed_m_per_s * dt;
    const Eigen::Vector2d move = gap.norm() > step_m ? Eigen::Vector2d(gap * (step_m / gap.norm())) : gap;
    s.reference_xy_m += move;
    s.catchup_xy_m += move;
    if (gap.norm() <= step_m) s.phase = Stroke::Phase::approach;
  }
  command({s.reference_xy_m.x(), s.reference_xy_m.y(), top - s.depth_m}, 0.0);
}

void WipingController::stepStroke() {
  Stroke& s = *stroke_;
  const double dt = world_->spec().dt_s;
  const double top = setup_.scene.table_top_z_m;
  const double measured_n = normalForce_n(world_->flangePose(), world_->sensorWrench());
  switch (s.phase) {
    case Stroke::Phase::approach:
      s.depth_m += (s.depth_m < -setup_.motion.slow_zone_m ? setup_.motion.approach_speed_m_per_s
                                                           : setup_.motion.contact_speed_m_per_s) * dt;
      if (measured_n >= setup_.force.contact_threshold_n) {
        landed();
        if (s.phase != Stroke::Phase::press) return stepRelanding();
      } else if (s.depth_m > setup_.force.max_press_depth_m) {
        stroke_status_ = SkillStatus::Failure;  // no table where it should be
        s.phase = Stroke::Phase::done;
      }
      return command({s.reference_xy_m.x(), s.reference_xy_m.y(), top - s.depth_m}, 0.0);
    case Stroke::Phase::lift:
    case Stroke::Phase::shift:
      return stepRelanding();
    case Stroke::Phase::press: {
      s.force.update(measured_n, dt);
      const Eigen::Vector3d pad = padPosition_m();
      s.measured.head<2>() = pad.head<2>();
      if (s.measured.size() == 3) s.measured[2] = s.rollout.position()[2];
      s.rollout.step(dt, s.measured);
      const double gap = s.catchup_xy_m.norm(), shrink = setup_.motion.stroke_speed_m_per_s * dt;
      s.catchup_xy_m *= gap > shrink ? (gap - shrink) / gap : 0.0;
      s.reference_xy_m = s.rollout.position().head<2>() + s.catchup_xy_m;
      const double true_n = trueNormalForce_n();
      if (!disturbed_) stats_.force_max_n = std::max(stats_.force_max_n, true_n);
      if (world_->time_s() - s.contact_s >= setup_.force.settle_s) {
        const double e = true_n - setup_.force.contact_force_n;
        (disturbed_ ? stats_.disturbed_force_sq_error_sum : stats_.force_sq_error_sum) += e * e;
        ++(disturbed_ ? stats_.disturbed_force_samples : stats_.force_samples);
      }
      if (s.rollout.done()) {
        s.phase = Stroke::Phase::done;
        stroke_status_ = SkillStatus::Success;
        ++stats_.strokes_completed;
      }
      break;
    }
    case Stroke::Phase::done:
      s.force.update(measured_n, dt);
      break;
  }
  command({s.reference_xy_m.x(), s.reference_xy_m.y(), top - s.force.depth_m()}, s.force.feedforward_n());
}

}  // namespace tasks::wiping
