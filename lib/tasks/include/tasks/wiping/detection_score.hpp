#pragma once
// Scoring detections against the simulator's truth: for metrics and logs only, never for decisions.
// A true part counts as visible in a frame when it lies on the table inside the image and the camera
// sees its top (some pixel around its top centre reads its depth within half a part: nothing nearer,
// such as the wiper, hides it). Detections and visible parts are paired greedily by distance in the
// table plane, closest first, up to `gate_m`.
#include <Eigen/Core>
#include <vector>

#include "sim/depth_image.hpp"
#include "tasks/wiping/part_detection.hpp"
#include "tasks/wiping/sweep_plan.hpp"

namespace tasks::wiping {

struct DetectionMatch {
  int part = -1;       ///< index of the true part it matched, −1: a false blob
  double error_m = 0;  ///< distance in the table plane to that part
};

struct FrameScore {
  std::vector<DetectionMatch> matches;  ///< one per detection, in the frame's order
  int visible = 0, matched = 0, missed = 0, false_blobs = 0;
  int occluded = 0;  ///< on the table, in the image, hidden by something nearer
};

FrameScore scoreDetections(const DetectionFrame& frame, const std::vector<Eigen::Vector3d>& truth_m,
                           const sim::DepthImage& image, const SceneGeometry& scene, double gate_m);

}  // namespace tasks::wiping
