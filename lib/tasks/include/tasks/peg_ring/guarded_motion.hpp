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
  /// Advances one physics step; `force_n` is the (filtered) measured |f|. Returns the tip set point. No allocation.
  Eigen::Vector3d step(double dt_s, double force_n);
  void stop() { active_ = false; }
  /// Holds the set point at `tip_m` from now on (the rollout no longer advances).
  void holdAt(const Eigen::Vector3d& tip_m) {
    set_point_m_ = tip_m;
    held_ = true;
  }
  bool held() const { return held_; }

  bool active() const { return active_; }
  bool finished() const { return active_ && rollout_ && rollout_->done(); }
  bool guardTripped() const { return guard_tripped_; }
  const Eigen::Vector3d& setPoint() const { return set_point_m_; }

 private:
  std::optional<dmp::Rollout> rollout_;
  Eigen::Vector3d set_point_m_ = Eigen::Vector3d::Zero();
  double guard_force_n_ = 0;
  int guard_debounce_steps_ = 1;
  int guard_run_ = 0;  ///< consecutive steps above the guard
  bool active_ = false;
  bool guard_tripped_ = false;
  bool held_ = false;
};

}  // namespace tasks::peg_ring
