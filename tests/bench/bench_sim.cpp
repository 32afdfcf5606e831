// Physics throughput of the peg-ring scene (1 ms step, one thread), in the states the peg-ring task
// spends its steps in. Run on a quiet machine (check `uptime`); the figures go into lib/sim/README.md.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#include "../sim/arm_landing.hpp"
#include "../sim/sim_test_support.hpp"
#include "peg_press.hpp"
#include "sim/probe.hpp"
#include "sim/world.hpp"

namespace {

// SKILL_BENCH_WORLD=/path/to/world.json benchmarks a variant (solver settings, piece counts).
sim::WorldSpec pegRing() {
  const char* variant = std::getenv("SKILL_BENCH_WORLD");
  return sim::loadWorldSpec(variant ? variant : std::string(SKILL_SOURCE_DIR) + "/worlds/peg_ring.json");
}

void stepRate(benchmark::State& state, sim::World& world) {
  for (auto _ : state) world.step();
  state.counters["steps_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["real_time_factor"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * world.spec().dt_s, benchmark::Counter::kIsRate);
  state.counters["in_contact"] = world.groundTruth().tool_in_contact ? 1 : 0;
}

// Args: offset (µm), press force (N). 3000 µm lands on the ring top; 500 µm goes in and presses on the table.
void BM_PegPressed(benchmark::State& state) {
  sim::World world(pegRing(), 1);
  bench::guardedPress(world, 1e-6 * static_cast<double>(state.range(0)), static_cast<double>(state.range(1)), 200);
  stepRate(state, world);
}

// The same press with the peg on a URDF arm: the arm's cost next to the free flange's BM_PegPressed in the
// same run.
void armPegPressed(benchmark::State& state, const sim::WorldSpec& spec) {
  sim::World world(spec, 1);
  bench::guardedPress(world, 1e-6 * static_cast<double>(state.range(0)), static_cast<double>(state.range(1)), 200);
  stepRate(state, world);
}

// The UR5e-class arm (worlds/robots/cobot6.json). Third arg: 1 the operational-space law (the default), 0 the
// Jacobian-transpose law.
void BM_ArmPegPressed(benchmark::State& state) {
  const char* variant = std::getenv("SKILL_BENCH_WORLD");
  armPegPressed(state, variant ? sim::loadWorldSpec(variant, {"robot=robots/cobot6.json"})
                               : sim_test::armWorldSpec("peg_ring.json", "cobot6", state.range(2) == 1));
}

// The mesh arm (worlds/robots/ur5_mesh.json): links as convex hulls of 48 vertices.
void BM_MeshArmPegPressed(benchmark::State& state) {
  const char* variant = std::getenv("SKILL_BENCH_WORLD");
  armPegPressed(state, sim::loadWorldSpec(variant ? variant : sim_test::worldPath("peg_ring.json"),
                                          {"robot=robots/ur5_mesh.json"}));
}

// Free motion 3 mm above the ring top (transfer between attempts): no tool contact.
void BM_PegAboveRing(benchmark::State& state) {
  sim::World world(pegRing(), 1);
  Eigen::Isometry3d flange = world.groundTruth().pose("ring");
  flange.translation() += Eigen::Vector3d(0.002, 0, 0.003) - world.flangeToToolTip().translation();
  world.resetFlange(flange);
  long long i = 0;
  for (auto _ : state) {
    Eigen::Isometry3d target = flange;
    target.translation().x() += 0.004 * std::sin(1e-3 * static_cast<double>(++i));
    world.commandFlangePose(target);
    world.step();
  }
  state.counters["steps_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_WorldBuild(benchmark::State& state) {
  const auto spec = pegRing();
  for (auto _ : state) {
    sim::World world(spec, 1);
    benchmark::DoNotOptimize(world.time_s());
  }
}

// A trial's world on the URDF arm, as a run builds one per trial: with the chain the spec parsed once
// (Arg 1), and reading the URDF again for each World as every World did before (Arg 0).
void BM_ArmWorldBuild(benchmark::State& state) {
  sim::WorldSpec spec = sim::loadWorldSpec(std::string(SKILL_SOURCE_DIR) + "/worlds/peg_ring.json", {"robot=robots/cobot6.json"});
  if (state.range(0) == 0) spec.robot->chain = nullptr;
  for (auto _ : state) {
    sim::World world(spec, 1);
    benchmark::DoNotOptimize(world.time_s());
  }
}

// The same on the mesh arm: each World shrinks the chain's hulls (nine of 48 vertices) by the margin.
void BM_MeshArmWorldBuild(benchmark::State& state) {
  const sim::WorldSpec spec =
      sim::loadWorldSpec(std::string(SKILL_SOURCE_DIR) + "/worlds/peg_ring.json", {"robot=robots/ur5_mesh.json"});
  for (auto _ : state) {
    sim::World world(spec, 1);
    benchmark::DoNotOptimize(world.time_s());
  }
}

// One decision as the task makes it, world built each time: descent from 3 mm above, guard, 6 N
// press, 0.1 s settle. Arg: offset (µm).
void BM_TaskAttempt(benchmark::State& state) {
  const auto spec = pegRing();
  long long steps = 0;
  for (auto _ : state) {
    sim::World world(spec, 1);
    steps += bench::guardedPress(world, 1e-6 * static_cast<double>(state.range(0)), 6.0, 100);
  }
  state.counters["steps_per_attempt"] = static_cast<double>(steps) / static_cast<double>(state.iterations());
  state.counters["steps_per_s"] = benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsRate);
}

// One `harness probe` descent-and-settle (world built each time).
void BM_ProbeAttempt(benchmark::State& state) {
  const auto spec = pegRing();
  long long steps = 0;
  for (auto _ : state) steps += sim::runProbe(spec, 1, Eigen::Vector2d(0.002, 0.001)).steps;
  state.counters["steps_per_attempt"] = static_cast<double>(steps) / static_cast<double>(state.iterations());
  state.counters["steps_per_s"] = benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsRate);
}

// Issue 28's landing measurement, not a speed figure: the task's 6 N press landing 2 mm off the free ring's
// centre (tests/sim/arm_landing.hpp). Arg 0: the free flange, 1: cobot6 with the operational-space law,
// 2: cobot6 with the Jacobian-transpose law; second arg: the descent speed (mm/s; 80 is the descent skill's, the
// flange's experiments; experiments/peg_ring_arm.json's motion.contact_approach lands at its speed_m_per_s);
// third arg: the press ramp after the guard (ms; 0: the set point jumps to the press, as without the contact
// approach). The counters are the physics: the lateral force peak, how far the
// ring moved, the translational inertia the contact meets (kg, diagonal of the flange's Cartesian inertia),
// the coupling of a vertical push at the rim into sideways motion, and the controller's rate and latency.
void BM_LandingFigures(benchmark::State& state) {
  const std::vector<std::string> ideal = {"sensor.force_noise_std_n=0", "sensor.torque_noise_std_nm=0",
                                           "sensor.bias_walk_force_n_per_sqrt_s=0", "sensor.bias_walk_torque_nm_per_sqrt_s=0"};
  const sim::WorldSpec spec = state.range(0) == 0
                                  ? sim::loadWorldSpec(sim_test::worldPath("peg_ring.json"), ideal)
                                  : sim_test::armWorldSpec("peg_ring.json", "cobot6", state.range(0) == 1, ideal);
  sim_test::LandingFigures f;
  const double speed = 1e-3 * static_cast<double>(state.range(1));
  const double ramp_s = 1e-3 * static_cast<double>(state.range(2));
  for (auto _ : state) f = sim_test::landingFigures(spec, 0.002, 6.0, speed, 0.3, ramp_s);
  state.counters["lateral_peak_n"] = f.lateral_peak_n;
  state.counters["normal_peak_n"] = f.normal_peak_n;
  state.counters["ring_shift_mm"] = 1e3 * f.ring_shift_m;
  state.counters["tip_slide_mm"] = 1e3 * f.lateral_travel_m;
  state.counters["mass_xx_kg"] = f.inertia(0, 0);
  state.counters["mass_yy_kg"] = f.inertia(1, 1);
  state.counters["mass_zz_kg"] = f.inertia(2, 2);
  state.counters["mass_xz_kg"] = f.inertia(0, 2);
  state.counters["coupling"] = f.coupling;
  state.counters["rate_hz"] = spec.robot ? spec.robot->controller_rate_hz : 1.0 / spec.dt_s;
  state.counters["latency_steps"] = spec.robot ? spec.robot->latency_steps : 0;
}

}  // namespace

BENCHMARK(BM_LandingFigures)
    ->ArgsProduct({{0, 1, 2}, {80, 20, 10}, {0}})
    ->ArgsProduct({{0, 1}, {10, 5}, {30}})
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PegPressed)->Args({3000, 6})->Args({500, 6})->Args({3000, 30})->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ArmPegPressed)->Args({3000, 6, 1})->Args({500, 6, 1})->Args({3000, 6, 0})->Args({500, 6, 0})->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_MeshArmPegPressed)->Args({3000, 6})->Args({500, 6})->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PegAboveRing)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_WorldBuild)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ArmWorldBuild)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MeshArmWorldBuild)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TaskAttempt)->Arg(3000)->Arg(500)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ProbeAttempt)->Unit(benchmark::kMillisecond);
