// bench_bls: the costs the peg-ring policy pays. Targets (issue 4): a one-sample recursive_ridge update
// <= 1 ms at ~1100 nodes and >= 20x faster than the refit it replaces.
#include <benchmark/benchmark.h>

#include "bls/broad_learning_system.hpp"
#include "common/random.hpp"

namespace {

struct Data {
  Eigen::MatrixXd X, Y;
};

Data wrenchData(Eigen::Index n, std::uint64_t seed) {
  common::Random rng(seed);
  Data d{Eigen::MatrixXd(n, 6), Eigen::MatrixXd(n, 2)};
  for (Eigen::Index i = 0; i < n; ++i) {
    for (int j = 0; j < 6; ++j) d.X(i, j) = (j < 3 ? 20.0 : 2.0) * rng.normal(0.0, 1.0);
    d.Y(i, 0) = std::tanh(d.X(i, 0) / 20.0) + 0.1 * d.X(i, 4);
    d.Y(i, 1) = std::sin(d.X(i, 1) / 20.0) * d.X(i, 3) / 2.0;
  }
  return d;
}

// 100 feature nodes (10 windows x 10) + 1000 enhancement nodes = 1100 nodes.
bls::Config benchConfig(bls::UpdateMethod update) {
  bls::Config c;
  c.feature_windows = 10;
  c.nodes_per_window = 10;
  c.enhancement_nodes = 1000;
  c.update = update;
  return c;
}

void BM_Fit(benchmark::State& state) {
  const Data d = wrenchData(static_cast<Eigen::Index>(state.range(0)), 1);
  for (auto _ : state) {
    bls::BroadLearningSystem model(benchConfig(bls::UpdateMethod::recursive_ridge));
    benchmark::DoNotOptimize(model.fit(d.X, d.Y));
  }
}
// 1000 samples: the fit; 1001: the refit that one new sample would otherwise cost.
BENCHMARK(BM_Fit)->Arg(1000)->Arg(1001)->Unit(benchmark::kMillisecond);

void BM_FitGreville(benchmark::State& state) {
  const Data d = wrenchData(1001, 1);
  for (auto _ : state) {
    bls::BroadLearningSystem model(benchConfig(bls::UpdateMethod::greville));
    benchmark::DoNotOptimize(model.fit(d.X, d.Y));
  }
}
BENCHMARK(BM_FitGreville)->Unit(benchmark::kMillisecond);

void addOneSample(benchmark::State& state, bls::UpdateMethod update) {
  const Data d = wrenchData(1000 + 4096, 2);
  bls::BroadLearningSystem model(benchConfig(update));
  model.fit(d.X.topRows(1000), d.Y.topRows(1000));
  Eigen::Index next = 1000;
  for (auto _ : state) {
    // Greville's cost grows with the stored samples (O(N k)); the iteration count is capped so N stays ~1000.
    model.addSamples(d.X.row(next), d.Y.row(next));
    ++next;
  }
  state.counters["nodes"] = static_cast<double>(model.nodes());
  state.counters["samples_at_end"] = static_cast<double>(model.samples());
}

void BM_AddSampleRecursiveRidge(benchmark::State& state) { addOneSample(state, bls::UpdateMethod::recursive_ridge); }
BENCHMARK(BM_AddSampleRecursiveRidge)->Iterations(2000)->Unit(benchmark::kMicrosecond);

void BM_AddSampleGreville(benchmark::State& state) { addOneSample(state, bls::UpdateMethod::greville); }
BENCHMARK(BM_AddSampleGreville)->Iterations(100)->Unit(benchmark::kMicrosecond);

void BM_PredictOne(benchmark::State& state) {
  const Data d = wrenchData(1000, 3);
  bls::BroadLearningSystem model(benchConfig(bls::UpdateMethod::recursive_ridge));
  model.fit(d.X, d.Y);
  const Eigen::MatrixXd x = d.X.row(0);
  for (auto _ : state) benchmark::DoNotOptimize(model.predict(x));
}
BENCHMARK(BM_PredictOne)->Unit(benchmark::kMicrosecond);

}  // namespace
