#pragma once
// Helpers shared by the sim tests: the committed worlds, and variants of them built in code.
#include <cmath>
#include <string>
#include <vector>

#include "common/json_file.hpp"
#include "sim/world.hpp"
#include "support/paths.hpp"

namespace sim_test {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kPegRadiusM = 0.019;  ///< worlds/peg_ring.json's peg

/// The impedance of the physics tests: stiff laterally, free along z (the press is a force, not a pose).
inline const std::vector<std::string> kFreeZ = {"impedance.stiffness_n_per_m=[5000,5000,0]",
                                                "impedance.damping_n_s_per_m=[150,150,60]"};

inline std::vector<std::string> with(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

/// A serial arm's standard DH table (metres, radians), typed from the maker's data independently of its URDF.
struct DhTable {
  double a_m[6], d_m[6], alpha_rad[6];
};

/// DH frames 0 (the base, turned by π about z: the robot files' base_yaw_rad, or the URDF's `base` frame) to 6.
inline std::vector<Eigen::Isometry3d> dhFrames(const DhTable& dh, const Eigen::VectorXd& q) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::AngleAxisd(kPi, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  std::vector<Eigen::Isometry3d> frames{t};
  for (int i = 0; i < 6; ++i) {
    Eigen::Isometry3d link = Eigen::Isometry3d::Identity();
    link.rotate(Eigen::AngleAxisd(q[i], Eigen::Vector3d::UnitZ()));
    link.translate(Eigen::Vector3d(dh.a_m[i], 0, dh.d_m[i]));
    link.rotate(Eigen::AngleAxisd(dh.alpha_rad[i], Eigen::Vector3d::UnitX()));
    frames.push_back(frames.back() * link);
  }
  return frames;
}

/// The world's flange pose the DH table gives: the flange faces away from the tool, DH frame 6 turned by π
/// about x.
inline Eigen::Isometry3d dhFlangePose(const DhTable& dh, const Eigen::VectorXd& q) {
  return dhFrames(dh, q).back() * Eigen::AngleAxisd(kPi, Eigen::Vector3d::UnitX());
}

/// The k-th of eight horizontal directions, turned 0.1 rad off the ring's symmetry axes.
inline Eigen::Vector2d direction(int k) {
  const double a = k * kPi / 4 + 0.1;
  return {std::cos(a), std::sin(a)};
}

/// Where a single contact force's line of action crosses the plane z = z_m of the sensor frame:
/// τ = p × F solved for p_x, p_y at p_z = z_m.
inline Eigen::Vector2d centreOfPressure(const sim::Wrench& w, double z_m) {
  const Eigen::Vector3d f = w.head<3>(), t = w.tail<3>();
  return {(z_m * f.x() - t.y()) / f.z(), (t.x() + z_m * f.y()) / f.z()};
}

inline std::string worldPath(const std::string& name) { return test_support::sourceDir() + "/worlds/" + name; }

/// worlds/peg_ring.json has a realistic F/T sensor (noise, drifting bias); the physics tests read the wrench
/// through an ideal one, and a test's own overrides come after these (ft_sensor_test sets its noise).
inline std::vector<std::string> idealSensor(const std::vector<std::string>& overrides) {
  std::vector<std::string> all = {"sensor.force_noise_std_n=0", "sensor.torque_noise_std_nm=0",
                                  "sensor.bias_walk_force_n_per_sqrt_s=0", "sensor.bias_walk_torque_nm_per_sqrt_s=0"};
  all.insert(all.end(), overrides.begin(), overrides.end());
  return all;
}

inline sim::WorldSpec pegRing(const std::vector<std::string>& overrides = {}) {
  return sim::loadWorldSpec(worldPath("peg_ring.json"), idealSensor(overrides));
}

inline common::Json worldJson(const std::string& name) { return common::readJsonFile(worldPath(name)); }

/// The peg-ring world without its ring and with a 20 mm sphere as the tool, whose single contact
/// point with the table makes penetration and force directly comparable with a contact law.
inline sim::WorldSpec sphereOnTable(const std::vector<std::string>& overrides = {}) {
  common::Json doc = worldJson("peg_ring.json");
  doc.erase("ring");
  doc["tool"] = {{"type", "sphere"}, {"diameter_m", 0.02}, {"mass_kg", 0.1}, {"material", "steel"}};
  doc["flange"]["start_position_m"] = {0.5, 0.0, 0.021};  // sphere 1 mm above the table
  for (const auto& o : idealSensor(overrides)) common::applyOverride(doc, o);
  return sim::parseWorldSpec(doc, "sphereOnTable");
}

/// The peg-ring world without its ring: the flat peg 1 mm above the table, for the face patch on a plane.
inline sim::WorldSpec pegOnTable(const std::vector<std::string>& overrides = {}) {
  common::Json doc = worldJson("peg_ring.json");
  doc.erase("ring");
  const double length = doc["tool"]["length_m"].get<double>();
  doc["flange"]["start_position_m"] = {0.5, 0.0, length + 0.001};
  for (const auto& o : overrides) common::applyOverride(doc, o);
  return sim::parseWorldSpec(doc, "pegOnTable");
}

inline void run(sim::World& world, double seconds) {
  const auto steps = static_cast<long long>(seconds / world.spec().dt_s + 0.5);
  for (long long i = 0; i < steps; ++i) world.step();
}

/// Presses the tool down with a feed-forward force (no z stiffness, so the force is exactly the
/// load) and returns the world after `seconds`.
inline sim::World pressed(const sim::WorldSpec& spec, double force_n, double seconds = 0.6) {
  sim::World world(spec, 1);
  sim::Wrench ff = sim::Wrench::Zero();
  ff[2] = -force_n;
  world.commandFeedforward(ff);
  run(world, seconds);
  return world;
}

inline double penetrationM(const sim::World& world) {
  return world.spec().table.top_z_m - world.toolTipPose().translation().z();
}

}  // namespace sim_test
