#pragma once
// One run of the peg-ring experiment: one seed, one sweep point. Setup (the paper's initialization):
// f_d from an insertion at the ring's true centre, then K calibration probes at 2 mm from it, each in a
// fresh world, label = the vector back to the centre. Then totalInsertions() trials, each in a fresh world:
// the initial point is drawn in the 1–5 mm annulus around the true centre, the tree is ticked from the root
// at bt_rate_hz while the world steps at its dt, until the force says "inserted" or the budget is spent.
//
// Determinism: every random draw derives from the run's seed through common::mixSeed (the trial's world, the
// trial's initial offset, the policy's weights), so a run's records depend on nothing but its inputs.
#include <cstdint>
#include <functional>
#include <string>

#include "sim/world.hpp"
#include "tasks/peg_ring/spec.hpp"
#include "tasks/peg_ring/records.hpp"
#include "tasks/recording/record_selection.hpp"
#include "tasks/recording/trial_recording.hpp"

namespace tasks::peg_ring {

/// Which trials to record and where their files go (`harness run --record`). Recording reads the world
/// and the tree; it never changes what a trial does.
struct RunRecording {
  RecordSelection selection;
  double rate_hz = kDefaultRecordRateHz;
  /// A kept trial: its recording (.rec bytes) and its tick trace as a BehaviorTree.CPP FileLogger2 log.
  std::function<void(const TrialRecord&, const std::string& rec, const std::string& btlog)> on_recording;
};

struct RunCallbacks {
  std::function<void(const RunHeader&)> on_header;
  std::function<void(const TrialRecord&)> on_trial;
  const RunRecording* recording = nullptr;  ///< nullptr: record nothing
  /// Applied to the truth the policy is handed (only `oracle` reads it: the ring's centre after a failed
  /// attempt); the logs and the setup's true centre read the real truth. Tests: garbage here must change no
  /// log of another policy (tests/tasks/peg_ring_blind_test.cpp).
  std::function<void(sim::GroundTruth&)> corrupt_policy_truth = nullptr;
};

struct RunTotals {
  long long steps = 0;
  double sim_time_s = 0;
};

/// Runs calibration and every trial, handing each record to the callbacks as soon as it is complete.
/// Throws common::InputError for bad task input (unreadable skill, tree, world); physics blow-ups are
/// recorded as the trial's error and the run goes on.
RunTotals runPegRing(const PegRingSpec& spec, const std::string& group, std::uint64_t seed,
                     const RunCallbacks& callbacks);

/// A grasp error (robot model): offset uniform in the disk of spec.grasp_offset_m, tilt uniform in
/// [0, spec.grasp_tilt_rad] about a uniformly random horizontal axis.
Grasp sampleGrasp(const RobotErrorSpec& spec, std::uint64_t seed);

/// A point uniform in the annulus [r_min, r_max] ("area" density) or with uniform radius ("radius").
Eigen::Vector2d sampleInitialOffset(const InitialOffsetSpec& spec, std::uint64_t seed);

}  // namespace tasks::peg_ring
