#pragma once
// A DMP motion of the peg tip, integrated at the physics rate and tracked by the impedance-controlled
// flange, with an optional force guard: once |f| exceeds the guard, the set point freezes where it is
// (a guarded move, as robot controllers run it at servo rate), so contact forces stay near the guard
// instead of growing with the controller's stiffness times the remaining path.
#include <Eigen/Geometry>
#include <optional>

#include "dmp/rollout.hpp"
#include "dmp/skill_spec.hpp"

namespace tasks::peg_ring {

class GuardedMotion {
 public:
  /// Starts a rollout of `skill` from `start_tip_m` to `goal_tip_m` over `duration_s`, shape scaled by
  /// L(b, c) = `shape_scale` (eq. 13; modified-variant skills). The guard trips when the force has exceeded
  /// `guard_force_n` (0 = no guard) for `guard_debounce_steps` consecutive steps.
  void start(const dmp::SkillSpec& skill, const Eigen::Vector3d& start_tip_m, const Eigen::Vector3d& goal_tip_m,
             double duration_s, double dt_s, const Eigen::Vector2d& shape_scale, double guard_force_n = 0,
             int guard_debounce_steps = 1);
  /// A straight move at constant `speed_m_per_s` (a controller's linear guarded move, e.g. "move until
  /// contact"): the set point advances along the line at that speed until it reaches `goal_tip_m`. The guard
  /// works as for a rollout.
  void startLinear(const Eigen::Vector3d& start_tip_m, const Eigen::Vector3d& goal_tip_m, double speed_m_per_s,
                   double guard_force_n = 0, int guard_debounce_steps = 1);
  /// Advances one physics step; `force_n` is the (filtered) measured |f|. Returns the tip set point. No allocation.
  Eigen::Vector3d step(double dt_s, double force_n);
  void stop() { active_ = false; }
  /// Holds the set point at `tip_m` from now on (the rollout no longer advances).
  void holdAt(const Eigen::Vector3d& tip_m) {
    set_point_m_ = tip_m;
    ramp_s_ = 0;
    held_ = true;
  }
  /// Holds as holdAt, but the set point travels to `tip_m` in a straight line over `duration_s` first (at a
  /// stuck contact the force follows the spring, so this ramps the force to the press).
  void rampTo(const Eigen::Vector3d& tip_m, double duration_s) {
    ramp_from_m_ = set_point_m_;
    ramp_to_m_ = tip_m;
    ramp_s_ = duration_s;
    ramp_elapsed_s_ = 0;
    held_ = true;
    if (!(duration_s > 0)) set_point_m_ = tip_m;
  }
  bool held() const { return held_; }

  bool active() const { return active_; }
  bool finished() const { return active_ && (linear_ ? linear_done_m_ >= linear_length_m_ : rollout_ && rollout_->done()); }
  bool guardTripped() const { return guard_tripped_; }
  const Eigen::Vector3d& setPoint() const { return set_point_m_; }

 private:
  // The set point at the start and the guard reset: what both kinds of motion begin with.
  void arm(const Eigen::Vector3d& start_tip_m, double guard_force_n, int guard_debounce_steps);
  std::optional<dmp::Rollout> rollout_;
  Eigen::Vector3d set_point_m_ = Eigen::Vector3d::Zero();
  double guard_force_n_ = 0;
  int guard_debounce_steps_ = 1;
  int guard_run_ = 0;  ///< consecutive steps above the guard
  bool active_ = false;
  bool guard_tripped_ = false;
  bool held_ = false;
  // the linear mode (startLinear)
  bool linear_ = false;
  Eigen::Vector3d linear_start_m_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d linear_direction_ = Eigen::Vector3d::Zero();
  double linear_length_m_ = 0, linear_done_m_ = 0, linear_speed_m_per_s_ = 0;
  // the ramp of a hold (rampTo)
  Eigen::Vector3d ramp_from_m_ = Eigen::Vector3d::Zero(), ramp_to_m_ = Eigen::Vector3d::Zero();
  double ramp_s_ = 0, ramp_elapsed_s_ = 0;
};

}  // namespace tasks::peg_ring
