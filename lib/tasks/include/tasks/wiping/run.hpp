#pragma once
// One wiping run: a fresh Bullet world from the seed, the tree of the experiment ticked at bt_rate_hz on
// simulation time, the WipingController stepped at every physics step, the human drags injected when their
// stroke reaches its progress mark. The batch runner (tasks/wiping/task.hpp) writes its files:
//   runs/<id>.jsonl     header, disturbances, every BT transition and node count (the tick trace), one
//                       "detections" record per camera frame (each detection [x_mm, y_mm, matched true part
//                       or -1, position error_mm]; visible, matched, missed, false, occluded), result
//   runs/<id>-path.csv  t_s,x,y,z,skill,disturbed,normal_force_n (pad centre, every sample period)
//   runs/<id>-parts.csv initial and final part positions
//   plots/path-<id>.png the paper's Fig. 7 (`harness plot`): path coloured by active skill, disturbances red
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "common/json_file.hpp"
#include "sim/world.hpp"
#include "tasks/recording/trial_recording.hpp"
#include "tasks/wiping/part_perception.hpp"
#include "tasks/wiping/wiping_controller.hpp"
#include "tasks/wiping/spec.hpp"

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
  std::vector<std::string> detection_lines;  ///< one "detections" record per camera frame (JSON Lines)
  DetectionStats detection;         ///< over every camera frame of the run
  DetectionStats layout_detection;  ///< frame 0: the scattered layout
  double camera_wall_s = 0;  ///< of wall_s: taking the camera's frames (ray casts, noise)
  /// WipingTrialOptions::record_rate_hz > 0: the run's frames (tasks/recording/trial_recording.hpp; the
  /// header lacks "group" and "run_id", which the caller adds before TrialRecorder::encode) and its tick trace
  /// as a BehaviorTree.CPP FileLogger2 log.
  std::shared_ptr<TrialRecorder> recorder;
  common::Json recording_header;
  std::string btlog;
};

struct WipingTrialOptions {
  /// Applied to the truth the oracle perception is handed (tests: garbage must not matter to a camera run,
  /// which is never handed the truth). Metrics and logs read the real truth.
  std::function<void(sim::GroundTruth&)> corrupt_truth;
  /// > 0: record the run (`harness run --record`) at this rate, from the simulation clock.
  double record_rate_hz = 0;
};

/// One run, from the world, skills and tree that parseWipingSpec loaded.
WipingRunResult runWipingTrial(const WipingSpec& spec, std::uint64_t seed,
                               const WipingTrialOptions& options = {});

common::Json resultToJson(const WipingRunResult& result);
/// Writes runs/<run_id>-path.csv, -parts.csv and then (last, atomically) runs/<run_id>.jsonl, whose header
/// names `run_id`, `group` and the seed: a log on disk means the run's files are all there.
void writeRunFiles(const std::string& out_dir, const std::string& run_id, const std::string& group,
                   const WipingSpec& spec, const WipingRunResult& result);

/// Writes plots/path-<run_id>.png with gnuplot from the run's CSV files; `log` is the run's parsed log
/// (header and result records). Throws std::runtime_error if gnuplot is missing or fails.
std::string plotWipingRun(const std::string& out_dir, const std::string& run_id, const common::Json& header,
                          const common::Json& result);

}  // namespace tasks::wiping
