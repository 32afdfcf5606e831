#pragma once
// skill::dmp — modified dynamic movement primitives (Dong, Si, Yang; paper eq. 1-13), learned from
// demonstrations with closed-form LWR or Ceres, stored in skill files.
//
// The API other code needs (lib/tasks moves a robot flange with it):
//
//   dmp::SkillSpec skill = dmp::readSkillFile("experiments/skills/insert.json");   // static description
//
//   // 1. A whole trajectory at once: new start, goal, duration and shape scale (b = width, c = height).
//   dmp::RolloutOptions opt;
//   opt.start = start_m; opt.goal = goal_m; opt.tau_s = 2.0; opt.scale_c = 2.0; opt.dt_s = 1e-3;
//   dmp::Trajectory traj = dmp::rolloutTrajectory(skill, opt);   // traj.t_s, traj.position (D x n), velocity
//
//   // 2. One control step at a time (a behavior-tree action's tick / the physics step):
//   dmp::Rollout rollout(skill, opt);           // allocates here, never in step()
//   while (!rollout.done()) {
//     rollout.step(dt_s);                       // or step(dt_s, measured_position) for phase stopping
//     command(rollout.position(), rollout.velocity());   // m, m/s; rollout.phase() in (0, 1]
//   }
//
//   // 3. Learning: dmp::fitSkill({dmp::readDemoCsv("demo.csv")}, dmp::FitOptions{}) -> SkillSpec;
//   //    dmp::writeSkillFile("skill.json", skill).
//
// Bad input (files, options) throws common::InputError naming the file and key; rollouts with
// start == goal fall back to R_g = I, s_g = 1 and say so in Rollout::warnings().
#include "dmp/basis.hpp"
#include "dmp/demo.hpp"
#include "dmp/fit.hpp"
#include "dmp/forcing_evaluator.hpp"
#include "dmp/forcing_transform.hpp"
#include "dmp/min_jerk.hpp"
#include "dmp/rollout.hpp"
#include "dmp/skill_file.hpp"
#include "dmp/skill_spec.hpp"
#include "dmp/variant.hpp"
