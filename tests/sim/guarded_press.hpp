#pragma once
// The peg-ring task's decision press, driven directly on sim::World (lib/tasks/src/peg_ring/context.cpp):
// the set point descends from above the ring; when the sensed |f| exceeds the guard force, it is held
// press_force / k_z below the tip where the contact is, so every decision is made at one normal force;
// the decision wrench is the mean sensor reading over the second half of the settle window.
#include <Eigen/Core>

#include "sim/world.hpp"

namespace sim_test {

struct PressOptions {
  double approach_height_m = 0.003;  ///< tip above the ring top at the start
  double descent_speed_m_per_s = 0.08;
  double descent_depth_m = 0.023;    ///< set point's final depth below the ring top (the table is at 20.5 mm)
  double guard_force_n = 3.0;
  double press_force_n = 6.0;
  double settle_s = 0.1;
};

struct PressResult {
  sim::Wrench wrench = sim::Wrench::Zero();  ///< mean over the second half of the settle
  bool inserted = false;                     ///< ground truth at the end
  bool contact = false;                      ///< the guard tripped
  double insertion_depth_m = 0;
};

inline PressResult guardedPress(const sim::WorldSpec& spec, const Eigen::Vector2d& offset_m,
                                const PressOptions& o = {}) {
  sim::World world(spec, 1);
  const Eigen::Isometry3d ring = world.groundTruth().pose("ring");
  const Eigen::Vector3d tip_offset = world.flangeToToolTip().translation();
  Eigen::Isometry3d flange = Eigen::Isometry3d::Identity();
  flange.translation() =
      ring.translation() + Eigen::Vector3d(offset_m.x(), offset_m.y(), o.approach_height_m) - tip_offset;
  world.resetFlange(flange);
  const double z_start = flange.translation().z();
  const double travel = o.approach_height_m + o.descent_depth_m;
  const double dt = spec.dt_s;
  const auto settle_steps = static_cast<long long>(o.settle_s / dt + 0.5);
  const long long max_steps = static_cast<long long>((travel / o.descent_speed_m_per_s + 0.5) / dt);
  PressResult out;
  long long contact_step = -1, averaged = 0;
  Eigen::Isometry3d target = flange;
  for (long long i = 0; i < max_steps + settle_steps; ++i) {
    if (contact_step < 0) {
      target.translation().z() = z_start - std::min(travel, o.descent_speed_m_per_s * (static_cast<double>(i + 1) * dt));
      world.commandFlangePose(target);
    }
    world.step();
    const sim::Wrench w = world.sensorWrench();
    if (contact_step < 0 && w.head<3>().norm() > o.guard_force_n) {
      contact_step = i;
      out.contact = true;
      target.translation().z() =
          world.toolTipPose().translation().z() - tip_offset.z() - o.press_force_n / spec.impedance.stiffness_n_per_m.z();
      world.commandFlangePose(target);
    }
    if (contact_step >= 0 && i - contact_step >= settle_steps / 2) {
      out.wrench += w;
      ++averaged;
    }
    if (contact_step >= 0 && i - contact_step >= settle_steps) break;
  }
  if (averaged > 0) out.wrench /= static_cast<double>(averaged);
  const sim::GroundTruth truth = world.groundTruth();
  const Eigen::Vector3d tip_in_ring = truth.pose("ring").inverse() * truth.tool_tip_pose.translation();
  out.insertion_depth_m = -tip_in_ring.z();
  out.inserted = out.insertion_depth_m >= spec.ring->insertion_depth_m &&
                 tip_in_ring.head<2>().norm() < 0.5 * spec.ring->inner_diameter_m;
  return out;
}

/// The task's wrench distance: force and torque / lever stacked (torques over the peg radius).
inline double wrenchDistanceN(const sim::Wrench& a, const sim::Wrench& b, double lever_m) {
  const sim::Wrench d = a - b;
  return std::sqrt(d.head<3>().squaredNorm() + d.tail<3>().squaredNorm() / (lever_m * lever_m));
}

}  // namespace sim_test
