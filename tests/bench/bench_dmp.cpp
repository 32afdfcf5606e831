// Speed of the DMP library: per-step cost of the integrators (3-D, 50 basis functions per dimension),
// the construction they exclude, a whole 1000-step rollout, and each fitting method on a 1000-sample
// 3-D demo (lwr also in its parts: demo preprocessing and the per-demo report rollout).
// Targets (issue 3): <= 100 ns per RK4 step, lwr fit <= 1 ms, ceres fit <= 50 ms.
#include <benchmark/benchmark.h>

#include "common/random.hpp"
#include "dmp/dmp.hpp"

namespace {

dmp::Demo arcDemo(int samples, double noise_m = 0) {
  Eigen::MatrixXd knots(3, 4);
  knots << 0.0, 0.05, 0.25, 0.30,  //
      0.0, 0.01, 0.03, 0.0,        //
      0.0, 0.10, 0.10, 0.0;
  dmp::Demo demo;
  demo.source = "bench";
  demo.columns = {"x", "y", "z"};
  demo.t_s = Eigen::VectorXd::LinSpaced(samples, 0.0, 2.0);
  demo.position = dmp::minimumJerk(Eigen::Vector4d(0, 0.6, 1.4, 2.0), knots, demo.t_s);
  common::Random rng(1);
  if (noise_m > 0)
    for (Eigen::Index i = 0; i < demo.position.size(); ++i) demo.position.data()[i] += rng.normal(0.0, noise_m);
  return demo;
}

const dmp::SkillSpec& skill50() {
  static const dmp::SkillSpec skill = [] {
    dmp::FitOptions options;
    options.basis_count = 50;
    options.method = dmp::FitMethod::lwr;
    return dmp::fitSkill({arcDemo(1000)}, options);
  }();
  return skill;
}

void stepBenchmark(benchmark::State& state, dmp::Integrator integrator) {
  dmp::RolloutOptions options;
  options.integrator = integrator;
  options.tau_s = 1.0;
  const int steps = 1000;  // one tau at 1 ms, then start over
  std::int64_t total = 0;
  for (auto _ : state) {
    state.PauseTiming();
    dmp::Rollout rollout(skill50(), options);
    state.ResumeTiming();
    for (int i = 0; i < steps; ++i) rollout.step(1e-3);
    benchmark::DoNotOptimize(rollout.position().data());
    total += steps;
  }
  state.SetItemsProcessed(total);  // ns per step = time per iteration / 1000
}

void BM_StepRk4(benchmark::State& state) { stepBenchmark(state, dmp::Integrator::rk4); }
void BM_StepSemiImplicitEuler(benchmark::State& state) { stepBenchmark(state, dmp::Integrator::semi_implicit_euler); }

// What BM_Step* leave out of the timing: building a Rollout (stability limit, variant transform,
// the forcing evaluator's windows and M W). Paid once per rollout, not per step.
void BM_RolloutConstruction(benchmark::State& state) {
  dmp::RolloutOptions options;
  options.tau_s = 1.0;
  for (auto _ : state) {
    dmp::Rollout rollout(skill50(), options);
    benchmark::DoNotOptimize(rollout.position().data());
  }
}

void BM_Rollout1000Steps(benchmark::State& state) {
  dmp::RolloutOptions options;
  options.tau_s = 1.0;
  options.dt_s = 1e-3;
  for (auto _ : state) benchmark::DoNotOptimize(dmp::rolloutTrajectory(skill50(), options));
}

void fitBenchmark(benchmark::State& state, dmp::FitMethod method) {
  const dmp::Demo demo = arcDemo(1000, 2e-4);
  dmp::FitOptions options;
  options.basis_count = 50;
  options.method = method;
  for (auto _ : state) benchmark::DoNotOptimize(dmp::fitSkill({demo}, options));
}

// The parts of an lwr fit: demo preprocessing (resampling, Savitzky-Golay smoothing and
// differentiation) and the per-demo quality report (a rollout at the demo's sample times).
void BM_PrepareDemo(benchmark::State& state) {
  const dmp::Demo demo = arcDemo(1000, 2e-4);
  for (auto _ : state) benchmark::DoNotOptimize(dmp::prepareDemo(demo));
}

void BM_EvaluateFit(benchmark::State& state) {
  const std::vector<dmp::PreparedDemo> prepared{dmp::prepareDemo(arcDemo(1000, 2e-4))};
  dmp::FitOptions options;
  for (auto _ : state) benchmark::DoNotOptimize(dmp::evaluateFit(skill50(), prepared, options.integration_dt_s));
}

void BM_FitLwr(benchmark::State& state) { fitBenchmark(state, dmp::FitMethod::lwr); }
void BM_FitCeres(benchmark::State& state) { fitBenchmark(state, dmp::FitMethod::ceres); }
void BM_FitCeresTrajectory(benchmark::State& state) { fitBenchmark(state, dmp::FitMethod::ceres_trajectory); }

}  // namespace

BENCHMARK(BM_StepRk4);
BENCHMARK(BM_StepSemiImplicitEuler);
BENCHMARK(BM_RolloutConstruction)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Rollout1000Steps)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PrepareDemo)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_EvaluateFit)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_FitLwr)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FitCeres)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FitCeresTrajectory)->Unit(benchmark::kMillisecond);
