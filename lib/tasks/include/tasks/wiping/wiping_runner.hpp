#pragma once
// Runs wiping experiments: per seed a fresh Bullet world, the tree of the experiment ticked at
// bt_rate_hz on simulation time, the WipingController stepped at every physics step, the human drags
// injected when their stroke reaches its progress mark. Writes the result directory:
//   summary.json            the keys of issue 8 (success, parts_in_zone_fraction, strokes,
//                           skill_executions, force_rms_error_n, force_max_n, max_deviation_m,
//                           recoveries, recovery_times_s), per run and aggregated; no wall times
//   timing.json             wall time, simulated time, physics steps per second
//   runs/seed-<n>.jsonl     header, disturbances, every BT transition and node count (the tick
//                           trace), recoveries, result
//   runs/seed-<n>-path.csv  t_s,x,y,z,skill,disturbed,normal_force_n (pad centre, every sample period)
//   runs/seed-<n>-parts.csv initial and final part positions
//   plots/path-seed-<n>.png the paper's Fig. 7: path coloured by active skill, disturbances in red
#include <cstdint>
#include <string>
#include <vector>

#include "common/json_file.hpp"
#include "tasks/wiping/wiping_controller.hpp"
#include "tasks/wiping/wiping_spec.hpp"

namespace tasks::wiping {

struct PathSample {
  double t_s = 0;
  Eigen::Vector3d pad_m = Eigen::Vector3d::Zero();
  int skill = 0;  ///< 0 none (holding), 1, 2, 3
  bool disturbed = false;
  double normal_force_n = 0;
};

struct DisturbanceWindow {
  double start_s = 0, duration_s = 0;
  Eigen::Vector3d displacement_m = Eigen::Vector3d::Zero();
};

struct WipingRunResult {
  std::uint64_t seed = 0;
  bool success = false;
  std::string tree_status;  ///< the root's last status ("SUCCESS", ... or "TIMEOUT")
  std::string error;        ///< a physics blow-up, if one ended the run
  int parts = 0, parts_in_zone = 0;
  double sim_time_s = 0, wall_s = 0;
  long long steps = 0;
  WipingStats stats;
  std::vector<DisturbanceWindow> disturbances;
  std::vector<PathSample> path;
  std::vector<Eigen::Vector3d> parts_initial_m, parts_final_m;
  std::vector<std::string> trace_lines;  ///< the BT tick trace (JSON Lines)
};

/// One run. Throws common::InputError for bad skill or tree files.
WipingRunResult runWipingTrial(const WipingExperimentSpec& spec, std::uint64_t seed);

common::Json resultToJson(const WipingRunResult& result);
/// The aggregate over runs: success = all succeeded; fractions, strokes and skill counts averaged;
/// force RMS pooled over all samples; maxima over runs; recoveries summed, their times concatenated.
common::Json summaryToJson(const WipingExperimentSpec& spec, const std::vector<WipingRunResult>& runs);

struct WipingRunOptions {
  std::string out_dir;
  std::vector<std::uint64_t> seeds;  ///< empty: the experiment's seeds
  bool plots = true;
  bool quiet = false;
};

/// Runs every seed and writes the result directory (see above). Returns the runs.
std::vector<WipingRunResult> runWipingExperiment(const WipingExperimentSpec& spec, const WipingRunOptions& options);

/// Writes plots/path-seed-<n>.png with gnuplot from the run's CSV files; returns false (and says why
/// in `message`) if gnuplot is missing or fails.
bool plotWipingRun(const std::string& out_dir, const WipingRunResult& result, const WipingExperimentSpec& spec,
                   std::string& message);

}  // namespace tasks::wiping
