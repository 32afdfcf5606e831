#pragma once
// The live motion layer of the wiping task: executes, one physics step at a time, the skill that the
// behavior tree last started, and keeps the task's statistics. BT leaf nodes (nodes.hpp) start,
// pause and poll skills; the runner calls step() before every World::step().
//
//   skill 1  transfer   modified DMP from the pad's position to the next stroke start at hover
//                       height, height profile scaled by L(1, c) (c = motion.transfer_height_scale)
//   skill 2  retreat    DMP to a point at hover height: leave the table after a stroke, or return to
//                       the stroke's track after a disturbance (re-planned from where the pad is while
//                       a hand still drags it: the robot yields instead of fighting the human)
//   skill 3  stroke     DMP in the table plane + NormalForceController along the normal; the set point
//                       descends at approach speed until contact, then the DMP's phase runs (slowed by
//                       phase stopping when the pad lags). A paused stroke resumes at its phase. With
//                       force.max_landing_height_m, a landing on an object (a part under the pad) lifts
//                       clear, moves the landing point back by the pad's depth and a part, and descends again.
//
// Positions are of the pad's bottom centre (the tool tip); the flange's set point follows from
// World::flangeToToolTip() and the pad's yaw across the sweep.
#include <Eigen/Geometry>
#include <memory>
#include <optional>
#include <vector>

#include "dmp/rollout.hpp"
#include "dmp/skill_spec.hpp"
#include "sim/world.hpp"
#include "tasks/wiping/force_controller.hpp"
#include "tasks/wiping/sweep_plan.hpp"

namespace tasks::wiping {

enum class SkillStatus { Idle, Running, Success, Failure };

/// One recovery from a disturbance: the stroke halted at `detected_s`, skill 2 ended at `returned_s`,
/// the pad was back in contact on the track at `resumed_s` (−1 while not yet).
struct RecoveryRecord {
  double detected_s = -1, returned_s = -1, resumed_s = -1;
  double max_deviation_m = 0;
};

struct WipingStats {
  int skill_starts[3] = {0, 0, 0};  ///< skill 1, 2, 3 executions started by the tree
  int skill2_replans = 0;
  int strokes_started = 0, strokes_completed = 0;
  int relandings = 0;  ///< landings on an object (force.max_landing_height_m) moved behind it
  double force_sq_error_sum = 0;  ///< over pressing samples after the settle time, no hand on the flange
  long long force_samples = 0;
  double disturbed_force_sq_error_sum = 0;  ///< the same while a hand drags the flange (reported apart)
  long long disturbed_force_samples = 0;
  double force_max_n = 0;          ///< largest true normal force during strokes (contact transients included)
  double max_deviation_m = 0;      ///< largest track deviation while a recovery was open
  std::vector<RecoveryRecord> recoveries;
  double forceRmsError_n() const;
  double disturbedForceRmsError_n() const;
};

/// Static inputs of a controller.
struct WipingSetup {
  MotionSpec motion;
  ForceSpec force;
  RecoverySpec recovery;
  SweepFrame frame;
  SceneGeometry scene;
  double pad_yaw_rad = 0;  ///< the pad's yaw for the whole run (padYawFor)
  const dmp::SkillSpec* skill1 = nullptr;
  const dmp::SkillSpec* skill2 = nullptr;
  const dmp::SkillSpec* skill3 = nullptr;
};

/// The pad's yaw for a run: the frame's (long side across the sweep), or on an arm, of that yaw and the yaw a
/// half turn away (the pad is symmetric about its centre, so both wipe alike), the one whose flange x axis lies
/// nearer the arm's at its home posture. An arm's last joint turns the flange about the table normal within a
/// finite range (arm7: ±2.9 rad around its home 0); the far choice starts it near an end and the sweep's turn
/// of the base joint then drives it into its limit (the rotated sweep on arm7: 2.3 rad at the start, 2.9 at
/// y = +0.2 m).
double padYawFor(const SweepFrame& frame, const sim::World& world);

/// The normal force (N) on the pad read from a wrench in the sensor (flange) frame: the component of
/// the force along world +z, which is what the table pushes back with.
double normalForce_n(const Eigen::Isometry3d& sensor_pose, const sim::Wrench& sensor_wrench);

class WipingController {
 public:
  WipingController(const WipingSetup& setup, sim::World& world);
  ~WipingController();
  WipingController(const WipingController&) = delete;
  WipingController& operator=(const WipingController&) = delete;

  /// Before every World::step(): advances the running skill and writes the flange command.
  void step();

  void startTransfer(const Eigen::Vector2d& stroke_start_xy_m);  ///< skill 1
  void startLeave();                                              ///< skill 2: lift where the pad is
  /// Skill 2: back above the paused stroke's track. `parts_m` (perception) moves the landing point back
  /// along the track until no part lies under the pad; the stroke catches up from there on resuming.
  void startReturnToTrack(const std::vector<Eigen::Vector3d>& parts_m);
  /// Skill 3: a new stroke, or the paused one resumed if it has the same start and end.
  void startStroke(const Eigen::Vector2d& start_xy_m, const Eigen::Vector2d& end_xy_m);
  /// A parent halted the stroke: hold the pad where it is, keep the phase.
  void pauseStroke();
  /// Stops any motion and holds the current pose (also ends a halted displacement skill).
  void hold();
  /// The runner says whether a hand is on the flange now: force samples then count apart.
  void setDisturbed(bool disturbed) noexcept { disturbed_ = disturbed; }

  SkillStatus moveStatus() const noexcept { return move_status_; }
  SkillStatus strokeStatus() const noexcept { return stroke_status_; }
  /// 0 none, 1, 2, 3: the skill now commanding the flange.
  int activeSkill() const noexcept { return active_skill_; }
  /// Pad centre vs the stroke's reference in the table plane (0 without a stroke).
  double trackDeviation_m() const;
  /// Fraction of the current stroke's length its reference has covered (0 without a stroke).
  double strokeProgress() const;
  bool strokePressing() const;
  const WipingStats& stats() const noexcept { return stats_; }
  const WipingSetup& setup() const noexcept { return setup_; }
  Eigen::Vector3d padPosition_m() const;
  double padSpeed_m_per_s() const;  ///< the pad centre's speed (world)
  double trueNormalForce_n() const;

 private:
  struct Move;
  struct Stroke;
  void startMove(const dmp::SkillSpec& skill, int skill_number, const Eigen::Vector3d& goal_m, double speed,
                 double height_scale);
  void stepMove();
  void stepStroke();
  void command(const Eigen::Vector3d& pad_m, double pressing_force_n);
  /// The approach touched something: press, or (on an object above the table) start relanding behind it.
  void landed();
  /// Lifting clear of an object and moving back before the approach resumes (Stroke::Phase::lift, shift).
  void stepRelanding();
  /// `xy_m` moved back along the stroke until the pad's footprint is free of parts.
  Eigen::Vector2d freeLanding(const Eigen::Vector2d& xy_m, const std::vector<Eigen::Vector3d>& parts_m) const;

  WipingSetup setup_;
  sim::World* world_;
  Eigen::Matrix3d pad_rotation_;
  Eigen::Vector3d hold_pad_m_;
  std::unique_ptr<Move> move_;
  std::unique_ptr<Stroke> stroke_;
  SkillStatus move_status_ = SkillStatus::Idle;
  SkillStatus stroke_status_ = SkillStatus::Idle;
  int active_skill_ = 0;
  bool disturbed_ = false;
  std::optional<std::size_t> open_recovery_;
  WipingStats stats_;
};

}  // namespace tasks::wiping
