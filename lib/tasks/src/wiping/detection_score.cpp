#include "tasks/wiping/detection_score.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>

namespace tasks::wiping {
namespace {

enum class Sight { out_of_view, occluded, visible };

Sight sightOf(const sim::DepthImage& image, const Eigen::Vector3d& top_m, double tolerance_m) {
  const Eigen::Vector3d p = image.camera_pose.inverse() * top_m;
  if (p.z() <= 0) return Sight::out_of_view;
  const Eigen::Vector2d uv = image.intrinsics.project(p);
  const int u = static_cast<int>(std::floor(uv.x())), v = static_cast<int>(std::floor(uv.y()));
  if (u < 0 || v < 0 || u >= image.intrinsics.width_px || v >= image.intrinsics.height_px) return Sight::out_of_view;
  for (int dv = -1; dv <= 1; ++dv)
    for (int du = -1; du <= 1; ++du) {
      const int uu = u + du, vv = v + dv;
      if (uu < 0 || vv < 0 || uu >= image.intrinsics.width_px || vv >= image.intrinsics.height_px) continue;
      const double z = image.at(uu, vv);
      if (z > 0 && z > p.z() - tolerance_m) return Sight::visible;
    }
  return Sight::occluded;
}

}  // namespace

FrameScore scoreDetections(const DetectionFrame& frame, const std::vector<Eigen::Vector3d>& truth_m,
                           const sim::DepthImage& image, const SceneGeometry& scene, double gate_m) {
  FrameScore score;
  score.matches.assign(frame.parts.size(), DetectionMatch{});
  std::vector<bool> visible(truth_m.size(), false), taken(truth_m.size(), false);
  for (std::size_t j = 0; j < truth_m.size(); ++j) {
    if (!onTable(scene, truth_m[j])) continue;
    const Eigen::Vector3d top = truth_m[j] + Eigen::Vector3d(0, 0, 0.5 * scene.part_size_m);
    const Sight sight = sightOf(image, top, 0.5 * scene.part_size_m);
    visible[j] = sight == Sight::visible;
    score.visible += visible[j] ? 1 : 0;
    score.occluded += sight == Sight::occluded ? 1 : 0;
  }
  std::vector<std::tuple<double, std::size_t, std::size_t>> pairs;
  for (std::size_t i = 0; i < frame.parts.size(); ++i)
    for (std::size_t j = 0; j < truth_m.size(); ++j) {
      const double d = (frame.parts[i].position_m - truth_m[j]).head<2>().norm();
      if (d <= gate_m) pairs.emplace_back(d, i, j);
    }
  std::sort(pairs.begin(), pairs.end());
  for (const auto& [d, i, j] : pairs) {
    if (score.matches[i].part >= 0 || taken[j]) continue;
    score.matches[i] = {static_cast<int>(j), d};
    taken[j] = true;
  }
  for (const auto& m : score.matches) score.false_blobs += m.part < 0 ? 1 : 0;
  for (std::size_t j = 0; j < truth_m.size(); ++j) {
    if (!visible[j]) continue;
    if (taken[j]) {
      ++score.matched;
    } else {
      ++score.missed;
    }
  }
  return score;
}

}  // namespace tasks::wiping
