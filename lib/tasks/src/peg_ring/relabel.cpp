#include "tasks/peg_ring/relabel.hpp"

namespace tasks::peg_ring {

std::vector<Eigen::Vector2d> relabelCorrections(const std::vector<Eigen::Vector2d>& points,
                                                const Eigen::Vector2d& hole_m) {
  std::vector<Eigen::Vector2d> labels;
  if (points.size() < 2) return labels;
  labels.reserve(points.size() - 1);
  for (std::size_t i = 0; i + 1 < points.size(); ++i) labels.push_back(hole_m - points[i]);
  return labels;
}

std::vector<Eigen::Vector2d> relabelCorrections(const std::vector<Eigen::Vector2d>& points) {
  if (points.empty()) return {};
  return relabelCorrections(points, points.back());
}

std::vector<LabelledSample> relabelAttempts(const std::vector<AttemptObservation>& attempts) {
  std::vector<Eigen::Vector2d> points;
  points.reserve(attempts.size());
  for (const auto& a : attempts) points.push_back(a.point_m);
  const auto labels = !attempts.empty() && attempts.back().located
                          ? relabelCorrections(points, attempts.back().located_centre_m)
                          : relabelCorrections(points);
  std::vector<LabelledSample> samples;
  samples.reserve(labels.size());
  for (std::size_t i = 0; i < labels.size(); ++i)
    if (!attempts[i].disturbed) samples.push_back({attempts[i].wrench, labels[i]});
  return samples;
}

}  // namespace tasks::peg_ring
