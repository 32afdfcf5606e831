#pragma once
// The wiping runner's perception loop. At every new camera frame it detects the parts (PartDetector, with
// the robot's own pad and flange masked from its known pose) and hands their positions to the tree; then,
// for metrics only, it scores the frame against the simulator's truth (scoreDetections). With
// PerceptionSource::oracle the tree gets the truth itself (an upper bound, labelled as such).
//
// With remember_hidden_parts, a part perceived in the last frame that no detection now lies near (within
// two part sizes: a pushed part moves about one per frame) is kept where it was unless the image shows bare
// table there or the robot's own pad or flange now fills that spot (two solids cannot overlap). So a part the
// hovering arm or pad hides is not forgotten, and TableClean cannot pass because the robot stands in the view.
#include <Eigen/Core>
#include <functional>
#include <vector>

#include "sim/world.hpp"
#include "tasks/wiping/detection_score.hpp"
#include "tasks/wiping/part_detection.hpp"
#include "tasks/wiping/spec.hpp"

namespace tasks::wiping {

/// Detection quality over the frames of a run (visible = seen by the camera, see detection_score.hpp).
struct DetectionStats {
  void add(const FrameScore& score);
  long long frames = 0, visible = 0, matched = 0, missed = 0, false_blobs = 0, occluded = 0;
  long long remembered = 0;      ///< hidden parts carried over from earlier frames, summed over frames
  std::vector<double> errors_m;  ///< per matched detection
  double wall_s = 0;             ///< spent detecting and scoring
  double recall() const { return visible > 0 ? static_cast<double>(matched) / static_cast<double>(visible) : 1.0; }
  double falsePerFrame() const { return frames > 0 ? static_cast<double>(false_blobs) / static_cast<double>(frames) : 0.0; }
  /// The q-quantile (0..1) of the position errors (0 without any).
  double errorQuantile_m(double q) const;
};

/// The robot's pad and flange as boxes, from its own flange pose and the tool's known geometry.
std::vector<RobotBox> robotBoxes(const sim::WorldSpec& world, const Eigen::Isometry3d& flange_pose);

class PartPerception {
 public:
  /// `corrupt_truth` (tests) is applied to the truth the oracle reads; the scoring reads the real truth.
  PartPerception(const PerceptionSpec& spec, const sim::WorldSpec& world, const SceneGeometry& scene,
                 std::function<void(sim::GroundTruth&)> corrupt_truth = {});

  /// After every physics step: a new camera frame is detected and scored (cheap otherwise). Returns true
  /// when the perceived parts changed.
  bool update(const sim::World& world);
  const std::vector<Eigen::Vector3d>& parts_m() const noexcept { return parts_m_; }
  const DetectionStats& stats() const noexcept { return stats_; }
  /// The first frame's alone: the scattered layout before the robot touched it.
  const DetectionStats& layoutStats() const noexcept { return layout_; }
  const DetectionFrame& lastFrame() const noexcept { return detector_.last(); }
  const FrameScore& lastScore() const noexcept { return score_; }

 private:
  PerceptionSpec spec_;
  SceneGeometry scene_;
  sim::WorldSpec world_;
  PartDetector detector_;
  std::function<void(sim::GroundTruth&)> corrupt_truth_;
  long long last_frame_ = -1;
  std::vector<Eigen::Vector3d> parts_m_, previous_m_;
  std::vector<RobotBox> robot_;
  FrameScore score_;
  DetectionStats stats_, layout_;
};

}  // namespace tasks::wiping
