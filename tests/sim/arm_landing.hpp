#pragma once
// The landing measurement of issue 28, shared by tests/sim/arm_physics_test.cpp and bench_sim: the task's
// guarded press (guarded_press.hpp: 3 N guard, then held 6 N / k_z below the contact) landing off the
// centre of the free ring, with what it did to the ring and the sensor, and the inertia the contact met.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "common/json_file.hpp"
#include "support/paths.hpp"
#include "sim/world.hpp"

namespace sim_test {

/// worlds/<world> on worlds/robots/<robot>.json, the robot inlined so that its keys can be set (a robot named by
/// file cannot take `robot.x=` overrides); `inertia_shaping` false selects the Jacobian-transpose law.
inline sim::WorldSpec armWorldSpec(const std::string& world, const std::string& robot, bool inertia_shaping,
                                   const std::vector<std::string>& overrides = {}) {
  const std::string worlds = test_support::sourceDir() + "/worlds/";
  common::Json doc = common::readJsonFile(worlds + world);
  common::Json arm = common::readJsonFile(worlds + "robots/" + robot + ".json");
  arm.erase("kind");
  arm["urdf"] = worlds + "robots/" + arm["urdf"].get<std::string>();
  arm["inertia_shaping"] = inertia_shaping;
  doc["robot"] = arm;
  for (const auto& o : overrides) common::applyOverride(doc, o);
  return sim::parseWorldSpec(doc, worlds + world);
}

struct LandingFigures {
  double lateral_peak_n = 0;    ///< max |(f_x, f_y)| of the true sensor wrench, contact to end of the settle
  double normal_peak_n = 0;     ///< max |f_z| over the same window
  double ring_shift_m = 0;      ///< how far the free ring moved (xy)
  double lateral_travel_m = 0;  ///< how far the tip slid sideways after the contact
  /// The inertia the contact meets at the flange (World::flangeCartesianInertia) just before the landing.
  Eigen::Matrix<double, 6, 6> inertia = Eigen::Matrix<double, 6, 6>::Zero();
  /// |lateral| / |vertical| acceleration of the peg rim's lowest point under a vertical force there, from
  /// that inertia: how much a vertical landing impulse turns into sideways motion at the contact.
  double coupling = 0;
};

/// `press_ramp_s` > 0: after the guard the set point travels to the press point over that time, as the task's
/// motion.contact_approach does (lib/tasks/src/peg_ring/guarded_motion.cpp), instead of jumping there.
inline LandingFigures landingFigures(const sim::WorldSpec& spec, double offset_m, double press_force_n = 6.0,
                                     double descent_speed_m_per_s = 0.08, double settle_s = 0.3,
                                     double press_ramp_s = 0.0) {
  sim::World world(spec, 1);
  const Eigen::Isometry3d ring0 = world.groundTruth().pose("ring");
  const Eigen::Isometry3d tip = world.flangeToToolTip();
  Eigen::Isometry3d flange = Eigen::Isometry3d::Identity();
  flange.translation() = ring0.translation() + Eigen::Vector3d(offset_m, 0, 0.003) - tip.translation();
  world.resetFlange(flange);
  LandingFigures out;
  out.inertia = world.flangeCartesianInertia();
  {
    // The rim point over the ring's top face (towards +x, away from the hole's centre) takes the first touch.
    const Eigen::Vector3d lever = tip.translation() + Eigen::Vector3d(0.5 * spec.tool.diameter_m, 0, 0);
    Eigen::Matrix<double, 6, 1> wrench;
    wrench << 0, 0, 1, lever.cross(Eigen::Vector3d::UnitZ());
    const Eigen::Matrix<double, 6, 1> accel = out.inertia.ldlt().solve(wrench);
    const Eigen::Vector3d at_rim = accel.head<3>() + accel.tail<3>().cross(lever);
    out.coupling = at_rim.head<2>().norm() / std::abs(at_rim.z());
  }
  const double dt = spec.dt_s, z_start = flange.translation().z(), travel = 0.026;
  const auto settle_steps = static_cast<long long>(settle_s / dt + 0.5);
  const auto max_steps = static_cast<long long>((travel / descent_speed_m_per_s + 0.5) / dt);
  long long contact_step = -1;
  Eigen::Isometry3d target = flange;
  double ramp_from_z = 0, press_z = 0;
  double tip_x_at_contact = 0;
  for (long long i = 0; i < max_steps + settle_steps; ++i) {
    if (contact_step < 0) {
      target.translation().z() = z_start - std::min(travel, descent_speed_m_per_s * static_cast<double>(i + 1) * dt);
      world.commandFlangePose(target);
    }
    world.step();
    const sim::Wrench w = world.sensorWrench();
    if (contact_step < 0 && w.head<3>().norm() > 3.0) {
      contact_step = i;
      tip_x_at_contact = world.toolTipPose().translation().x();
      ramp_from_z = target.translation().z();
      press_z = world.toolTipPose().translation().z() - tip.translation().z() -
                press_force_n / spec.impedance.stiffness_n_per_m.z();
      target.translation().z() = press_z;
    }
    if (contact_step >= 0) {
      const double done = press_ramp_s > 0 ? std::min(1.0, static_cast<double>(i - contact_step) * dt / press_ramp_s) : 1.0;
      target.translation().z() = ramp_from_z + done * (press_z - ramp_from_z);
      world.commandFlangePose(target);
    }
    if (contact_step >= 0) {
      const sim::Wrench t = world.trueSensorWrench();
      out.lateral_peak_n = std::max(out.lateral_peak_n, t.head<2>().norm());
      out.normal_peak_n = std::max(out.normal_peak_n, std::abs(t.z()));
      out.lateral_travel_m =
          std::max(out.lateral_travel_m, std::abs(world.toolTipPose().translation().x() - tip_x_at_contact));
      if (i - contact_step >= settle_steps) break;
    }
  }
  out.ring_shift_m = (world.groundTruth().pose("ring").translation() - ring0.translation()).head<2>().norm();
  return out;
}

}  // namespace sim_test
