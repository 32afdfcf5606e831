// Physics throughput of the peg-ring scene (1 ms step, one thread), in the states the peg-ring task
// spends its steps in. Run on a quiet machine (check `uptime`); the figures go into lib/sim/README.md.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdlib>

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

void armPegPressed(benchmark::State& state, const std::string& robot) {
  const char* variant = std::getenv("SKILL_BENCH_WORLD");
  sim::World world(sim::loadWorldSpec(variant ? variant : std::string(SKILL_SOURCE_DIR) + "/worlds/peg_ring.json",
                                      {"robot=" + robot}),
                   1);
  bench::guardedPress(world, 1e-6 * static_cast<double>(state.range(0)), static_cast<double>(state.range(1)), 200);
  stepRate(state, world);
}

// The same press with the peg on the UR5e-class arm (worlds/robots/cobot6.json): the arm's cost next to
// the free flange's BM_PegPressed in the same run.
void BM_ArmPegPressed(benchmark::State& state) { armPegPressed(state, "robots/cobot6.json"); }

// The same on the mesh arm (worlds/robots/ur5_mesh.json): links as convex hulls of 48 vertices.
void BM_MeshArmPegPressed(benchmark::State& state) { armPegPressed(state, "robots/ur5_mesh.json"); }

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

}  // namespace

BENCHMARK(BM_PegPressed)->Args({3000, 6})->Args({500, 6})->Args({3000, 30})->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ArmPegPressed)->Args({3000, 6})->Args({500, 6})->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_MeshArmPegPressed)->Args({3000, 6})->Args({500, 6})->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PegAboveRing)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_WorldBuild)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ArmWorldBuild)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MeshArmWorldBuild)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TaskAttempt)->Arg(3000)->Arg(500)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ProbeAttempt)->Unit(benchmark::kMillisecond);
