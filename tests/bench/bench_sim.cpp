// Physics throughput of the peg-ring scene while the peg is in contact (1 ms step, one thread).
// Run on a quiet machine (check `uptime`); the figures go into lib/sim/README.md.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdlib>

#include "sim/probe.hpp"
#include "sim/world.hpp"

namespace {

// SKILL_BENCH_WORLD=/path/to/world.json benchmarks a variant (solver settings, piece counts).
sim::WorldSpec pegRing() {
  const char* variant = std::getenv("SKILL_BENCH_WORLD");
  return sim::loadWorldSpec(variant ? variant : std::string(SKILL_SOURCE_DIR) + "/worlds/peg_ring.json");
}

// A world whose peg has been lowered at `offset_m` and pressed for 0.2 s: inserted (small offsets)
// or resting on the ring's top face (large ones).
sim::World pressedWorld(const sim::WorldSpec& spec, double offset_m) {
  sim::World world(spec, 1);
  Eigen::Isometry3d flange = world.groundTruth().ring_pose;
  const double tool_length = -world.flangeToToolTip().translation().z();
  flange.translation() += Eigen::Vector3d(offset_m, 0, tool_length + 0.002);
  world.resetFlange(flange);
  Eigen::Isometry3d target = flange;
  target.translation().z() -= 0.008;
  world.commandFlangePose(target);
  for (int i = 0; i < 200; ++i) world.step();
  return world;
}

void contactSteps(benchmark::State& state, double offset_m) {
  const auto spec = pegRing();
  sim::World world = pressedWorld(spec, offset_m);
  for (auto _ : state) world.step();
  state.counters["steps_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["real_time_factor"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * spec.dt_s, benchmark::Counter::kIsRate);
  state.counters["in_contact"] = world.groundTruth().tool_in_contact ? 1 : 0;
}

void BM_PegOnRingTop(benchmark::State& state) { contactSteps(state, 0.003); }
void BM_PegInHole(benchmark::State& state) { contactSteps(state, 0.0005); }

void BM_WorldBuild(benchmark::State& state) {
  const auto spec = pegRing();
  for (auto _ : state) {
    sim::World world(spec, 1);
    benchmark::DoNotOptimize(world.time_s());
  }
}

// One whole descent-and-settle as the experiments run it (world built each time).
void BM_ProbeAttempt(benchmark::State& state) {
  const auto spec = pegRing();
  long long steps = 0;
  for (auto _ : state) steps += sim::runProbe(spec, 1, Eigen::Vector2d(0.002, 0.001)).steps;
  state.counters["steps_per_attempt"] = static_cast<double>(steps) / static_cast<double>(state.iterations());
}

}  // namespace

BENCHMARK(BM_PegOnRingTop)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PegInHole)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_WorldBuild)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ProbeAttempt)->Unit(benchmark::kMillisecond);
