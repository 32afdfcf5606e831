#include "tasks/peg_ring/guarded_motion.hpp"

#include <algorithm>

namespace tasks::peg_ring {

void GuardedMotion::start(const dmp::SkillSpec& skill, const Eigen::Vector3d& start_tip_m,
                          const Eigen::Vector3d& goal_tip_m, double duration_s, double dt_s, const Eigen::Vector2d& shape_scale,
                          double guard_force_n, int guard_debounce_steps) {
  dmp::RolloutOptions o;
  o.start = Eigen::VectorXd(start_tip_m);
  o.goal = Eigen::VectorXd(goal_tip_m);
  o.tau_s = duration_s;
  o.dt_s = dt_s;
  o.scale_b = shape_scale.x();
  o.scale_c = shape_scale.y();
  rollout_.emplace(skill, o);
  linear_ = false;
  arm(start_tip_m, guard_force_n, guard_debounce_steps);
}

void GuardedMotion::arm(const Eigen::Vector3d& start_tip_m, double guard_force_n, int guard_debounce_steps) {
  set_point_m_ = start_tip_m;
  guard_force_n_ = guard_force_n;
  guard_debounce_steps_ = guard_debounce_steps < 1 ? 1 : guard_debounce_steps;
  guard_run_ = 0;
  guard_tripped_ = false;
  held_ = false;
  ramp_s_ = ramp_elapsed_s_ = 0;
  active_ = true;
}

void GuardedMotion::startLinear(const Eigen::Vector3d& start_tip_m, const Eigen::Vector3d& goal_tip_m,
                                double speed_m_per_s, double guard_force_n, int guard_debounce_steps) {
  rollout_.reset();
  linear_ = true;
  linear_start_m_ = start_tip_m;
  const Eigen::Vector3d d = goal_tip_m - start_tip_m;
  linear_length_m_ = d.norm();
  linear_direction_ = linear_length_m_ > 0 ? Eigen::Vector3d(d / linear_length_m_) : Eigen::Vector3d::Zero();
  linear_done_m_ = 0;
  linear_speed_m_per_s_ = speed_m_per_s;
  arm(start_tip_m, guard_force_n, guard_debounce_steps);
}

Eigen::Vector3d GuardedMotion::step(double dt_s, double force_n) {
  if (!active_) return set_point_m_;
  if (guard_force_n_ > 0) {
    guard_run_ = force_n > guard_force_n_ ? guard_run_ + 1 : 0;
    if (guard_run_ >= guard_debounce_steps_) guard_tripped_ = true;
  }
  if (held_ && ramp_elapsed_s_ < ramp_s_) {
    ramp_elapsed_s_ = std::min(ramp_s_, ramp_elapsed_s_ + dt_s);
    set_point_m_ = ramp_from_m_ + (ramp_elapsed_s_ / ramp_s_) * (ramp_to_m_ - ramp_from_m_);
  }
  if (guard_tripped_ || held_) return set_point_m_;
  if (linear_) {
    if (linear_done_m_ < linear_length_m_) {
      linear_done_m_ = std::min(linear_length_m_, linear_done_m_ + linear_speed_m_per_s_ * dt_s);
      set_point_m_ = linear_start_m_ + linear_done_m_ * linear_direction_;
    }
  } else if (!rollout_->done()) {
    rollout_->step(dt_s);
    set_point_m_ = rollout_->position().head<3>();
  }
  return set_point_m_;
}

}  // namespace tasks::peg_ring
