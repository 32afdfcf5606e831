#include "tasks/wiping/part_perception.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace tasks::wiping {

void DetectionStats::add(const FrameScore& score) {
  ++frames;
  visible += score.visible;
  matched += score.matched;
  missed += score.missed;
  false_blobs += score.false_blobs;
  occluded += score.occluded;
  for (const auto& m : score.matches)
    if (m.part >= 0) errors_m.push_back(m.error_m);
}

double DetectionStats::errorQuantile_m(double q) const {
  if (errors_m.empty()) return 0.0;
  std::vector<double> sorted = errors_m;
  std::sort(sorted.begin(), sorted.end());
  const auto i = static_cast<std::size_t>(std::lround(q * static_cast<double>(sorted.size() - 1)));
  return sorted[i];
}

std::vector<RobotBox> robotBoxes(const sim::WorldSpec& world, const Eigen::Isometry3d& flange_pose) {
  std::vector<RobotBox> boxes(2);
  boxes[0].pose = flange_pose * Eigen::Translation3d(0, 0, -0.5 * world.tool.size_m.z());
  boxes[0].size_m = world.tool.size_m;
  boxes[1].pose = flange_pose * Eigen::Translation3d(0, 0, 0.5 * world.flange.size_m.z());
  boxes[1].size_m = world.flange.size_m;
  return boxes;
}

PartPerception::PartPerception(const PerceptionSpec& spec, const sim::WorldSpec& world, const SceneGeometry& scene,
                               std::function<void(sim::GroundTruth&)> corrupt_truth)
    : spec_(spec),
      scene_(scene),
      world_(world),
      detector_(spec.detection),
      corrupt_truth_(std::move(corrupt_truth)) {}

bool PartPerception::update(const sim::World& world) {
  if (spec_.source == PerceptionSource::oracle) {
    sim::GroundTruth truth = world.groundTruth();  // the decision path's truth: the corruption reaches it
    if (corrupt_truth_) corrupt_truth_(truth);
    parts_m_ = truth.positions("part");
    return true;
  }
  const sim::DepthImage* image = world.depthImage();
  if (image == nullptr || image->frame == last_frame_) return false;
  const auto wall_start = std::chrono::steady_clock::now();
  last_frame_ = image->frame;
  // The robot knows where its own pad and flange are (its kinematics): their points are not parts.
  robot_ = robotBoxes(world_, world.flangePose());
  const DetectionFrame& frame = detector_.detect(*image, robot_);
  previous_m_.swap(parts_m_);
  parts_m_.clear();
  for (const auto& p : frame.parts) parts_m_.push_back(p.position_m);
  long long remembered = 0;
  if (spec_.remember_hidden_parts && frame.frame > 0) {
    const double gate_m = 2.0 * spec_.detection.part_size_m;
    for (const Eigen::Vector3d& q : previous_m_) {
      const bool detected = std::any_of(frame.parts.begin(), frame.parts.end(), [&](const DetectedPart& p) {
        return (p.position_m - q).head<2>().norm() < gate_m;
      });
      if (detected || insideRobot(robot_, 0.0, q) || detector_.showsTableAt(q)) continue;
      parts_m_.push_back(q);
      ++remembered;
    }
  }

  // Metrics: the real truth, beside the detections, never fed back.
  score_ = scoreDetections(frame, world.groundTruth().positions("part"), *image, scene_, spec_.match_gate_m);
  stats_.add(score_);
  stats_.remembered += remembered;
  if (layout_.frames == 0) layout_.add(score_);
  stats_.wall_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return true;
}

}  // namespace tasks::wiping
