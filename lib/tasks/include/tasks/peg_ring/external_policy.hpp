#pragma once
// A peg-ring policy whose model lives outside the harness (`policy.type` "external"): the program that embeds
// the harness (the Python module skill_harness) installs a factory of CorrectionModels before it runs a batch,
// and this policy forwards calibration, prediction and learning to the model the factory makes for each run.
// Everything else is the harness's own: the step rules of the BLS policy (the clip, the reversal clip, the
// search disk; correction_step.hpp), the relabelled samples of §III.B.4 (relabel.hpp), the logs.
//
// The model sees what the C++ policies see and nothing more: sensor-frame wrenches (N, N·m) and corrections
// in world xy (m). No ground truth reaches it.
#include <functional>
#include <memory>
#include <vector>

#include "tasks/peg_ring/correction_step.hpp"
#include "tasks/peg_ring/policy.hpp"

namespace tasks::peg_ring {

/// A learner of wrench -> correction. An exception thrown by any method fails the run (the batch goes on).
class CorrectionModel {
 public:
  virtual ~CorrectionModel() = default;
  /// The labelled calibration probes (label: the vector from the probe back to the taught centre).
  virtual void calibrate(const std::vector<LabelledSample>& samples) = 0;
  /// The correction (world xy, m) for a failed attempt's settled wrench: the next point is the failed one plus
  /// this correction under the step rules. Asked after every failed attempt, the budget's last one included.
  virtual Eigen::Vector2d predict(const Wrench& wrench) = 0;
  /// The relabelled failed attempts of a successful insertion (never empty).
  virtual void update(const std::vector<LabelledSample>& samples) = 0;
  /// An insertion ended (before update): whether the cell detected a success, and every attempt's observation.
  virtual void endInsertion(bool /*succeeded*/, const std::vector<AttemptObservation>& /*attempts*/) {}
};

/// Makes the model of one run from the run's policy section and the policy's seed (common::mixSeed of the run's
/// seed, as the BLS weights get).
using CorrectionModelFactory =
    std::function<std::unique_ptr<CorrectionModel>(const PolicySpec& spec, std::uint64_t seed)>;

/// Installs the factory of `policy.type` "external" for this process and the runs it forks (empty: none).
void setCorrectionModelFactory(CorrectionModelFactory factory);
/// Whether a factory is installed (an experiment naming "external" is refused at parse time without one).
bool hasCorrectionModelFactory();
/// The policy of `policy.type` "external" (throws std::logic_error without a factory).
std::unique_ptr<Policy> makeExternalPolicy(const PolicySpec& spec, std::uint64_t seed);

class ExternalPolicy final : public Policy {
 public:
  ExternalPolicy(const PolicySpec& spec, std::unique_ptr<CorrectionModel> model);
  const char* name() const override { return "external"; }
  void calibrate(const std::vector<LabelledSample>& samples) override;
  void beginInsertion(const Eigen::Vector2d& start_point_m) override { step_.begin(start_point_m); }
  Eigen::Vector2d nextPoint(const AttemptObservation& failed, int attempt) override;
  void endInsertion(const std::vector<AttemptObservation>& attempts, bool succeeded) override;
  /// None: the model is asked only for decisions (nextPoint), once per failed attempt, so a model that steps an
  /// agent (skill_harness.PegRingEnv) sees every question once. The log keeps the move it caused (next_point_m).
  std::optional<Eigen::Vector2d> predictCorrection(const Wrench&) const override { return std::nullopt; }
  int modelSamples() const override { return samples_; }

 private:
  PolicySpec spec_;
  std::unique_ptr<CorrectionModel> model_;
  CorrectionStep step_;
  int samples_ = 0;
};

}  // namespace tasks::peg_ring
