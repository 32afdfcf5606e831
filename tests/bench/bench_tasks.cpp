// Wiping perception costs: one depth-camera frame of the tabletop world, one detection pass, and a whole
// nominal wiping run (seed 1) with the camera at 10 Hz and the camera's and detection's shares of it.
#include <benchmark/benchmark.h>

#include "sim/world.hpp"
#include "tasks/wiping/part_detection.hpp"
#include "tasks/wiping/part_perception.hpp"
#include "tasks/wiping/run.hpp"

namespace {

const std::string kRoot = SKILL_SOURCE_DIR;

void BM_DepthCameraFrame(benchmark::State& state) {
  const sim::WorldSpec spec = sim::loadWorldSpec(kRoot + "/worlds/tabletop.json");
  sim::World world(spec, 1);
  const Eigen::Isometry3d flange = world.flangePose();
  for (auto _ : state) {
    world.resetFlange(flange);  // takes a frame again
    benchmark::DoNotOptimize(world.depthImage()->depth_m.data());
  }
  state.counters["pixels"] = static_cast<double>(world.depthImage()->depth_m.size());
}
BENCHMARK(BM_DepthCameraFrame)->Unit(benchmark::kMillisecond);

void BM_PartDetection(benchmark::State& state) {
  const sim::WorldSpec spec = sim::loadWorldSpec(kRoot + "/worlds/tabletop.json");
  sim::World world(spec, 1);
  tasks::wiping::DetectionSpec detection;
  tasks::wiping::PartDetector detector(detection);
  const auto robot = tasks::wiping::robotBoxes(spec, world.flangePose());
  for (auto _ : state) benchmark::DoNotOptimize(detector.detect(*world.depthImage(), robot).parts.size());
  state.counters["parts"] = static_cast<double>(detector.last().parts.size());
}
BENCHMARK(BM_PartDetection)->Unit(benchmark::kMillisecond);

void BM_WipingRun(benchmark::State& state) {
  const auto spec = tasks::wiping::loadWipingSpec(kRoot + "/experiments/wiping/nominal.json");
  double sim_s = 0, camera_s = 0, detection_s = 0;
  for (auto _ : state) {
    const auto r = tasks::wiping::runWipingTrial(spec, 1);
    sim_s = r.sim_time_s;
    camera_s = r.camera_wall_s;
    detection_s = r.detection.wall_s;
  }
  state.counters["sim_s"] = sim_s;
  state.counters["camera_wall_s"] = camera_s;
  state.counters["detection_wall_s"] = detection_s;
}
BENCHMARK(BM_WipingRun)->Iterations(1)->Unit(benchmark::kSecond);

}  // namespace
