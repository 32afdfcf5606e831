#include "tasks/peg_ring/reference_policies.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <stdexcept>

namespace tasks::peg_ring {
namespace {

double angleOf(const Eigen::Vector2d& v) { return std::atan2(v.y(), v.x()); }

}  // namespace

void TorqueDirectionPolicy::calibrate(const std::vector<LabelledSample>& samples) {
  double c = 0, s = 0;
  for (const auto& sample : samples) {
    const Eigen::Vector2d torque = sample.wrench.segment<2>(3);
    if (torque.norm() == 0 || sample.correction_m.norm() == 0) continue;
    const double d = angleOf(sample.correction_m) - angleOf(torque);
    c += std::cos(d);
    s += std::sin(d);
  }
  if (c == 0 && s == 0) throw std::invalid_argument("torque_direction policy: no calibration sample with a torque");
  angle_rad_ = std::atan2(s, c);
}

std::optional<Eigen::Vector2d> TorqueDirectionPolicy::predictCorrection(const Wrench& wrench) const {
  const Eigen::Vector2d torque = wrench.segment<2>(3);
  const double n = torque.norm();
  if (n == 0) return Eigen::Vector2d(Eigen::Vector2d::Zero());
  return Eigen::Vector2d(Eigen::Rotation2Dd(angle_rad_) * (torque / n) * spec_.torque_step_m);
}

Eigen::Vector2d TorqueDirectionPolicy::nextPoint(const AttemptObservation& failed, int) {
  const Eigen::Vector2d next = failed.point_m + *predictCorrection(failed.wrench);
  if (!spec_.search_disk_clip) return next;
  return start_m_ + clipCorrection(next - start_m_, spec_.search_radius_m);
}

}  // namespace tasks::peg_ring
