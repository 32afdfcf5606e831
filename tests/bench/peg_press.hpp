#pragma once
// The peg-ring task's decision press, shared by bench_sim and bench_sim_mujoco.
#include "sim/world.hpp"

namespace bench {

// The task's decision press (lib/tasks/src/peg_ring/context.cpp): descend from 3 mm above the ring
// top at `offset_m` until |f| > 3 N, then hold the set point press_force / k_z below the tip.
// Returns the number of steps taken; the world is left pressing.
inline long long guardedPress(sim::World& world, double offset_m, double press_force_n, long long settle_steps) {
  const sim::WorldSpec& spec = world.spec();
  Eigen::Isometry3d flange = world.groundTruth().pose("ring");
  const Eigen::Vector3d tip = world.flangeToToolTip().translation();
  flange.translation() += Eigen::Vector3d(offset_m, 0, 0.003) - tip;
  world.resetFlange(flange);
  Eigen::Isometry3d target = flange;
  long long steps = 0, contact = -1;
  while (contact < 0 || steps - contact < settle_steps) {
    if (contact < 0) {
      target.translation().z() -= 0.08 * spec.dt_s;  // the insert skill's mean speed
      world.commandFlangePose(target);
    }
    world.step();
    ++steps;
    if (contact < 0 && world.sensorWrench().head<3>().norm() > 3.0) {
      contact = steps;
      target.translation().z() =
          world.toolTipPose().translation().z() - tip.z() - press_force_n / spec.impedance.stiffness_n_per_m.z();
      world.commandFlangePose(target);
    }
    if (steps > 2000) break;  // never reached: the benchmark reports in_contact = 0
  }
  return steps;
}

}  // namespace bench
