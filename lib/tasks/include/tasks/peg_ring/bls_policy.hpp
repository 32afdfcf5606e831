#pragma once
// The paper's policy (§III.B): a Broad Learning System maps the 6-D contact wrench of a failed attempt
// to a 2-D correction; the next insertion point is the current one plus the (clipped) correction. A
// correction that turns back against the previous step is shortened (reversal_step_ratio): a bisection
// instead of an oscillation across the hole.
// The next point is kept inside the search disk (search_radius_m around the start point): the robot knows
// the hole is within its initial uncertainty, and a wild prediction must not walk the peg off the ring.
//   calibrate:     fit on the K calibration probes (wrench at 2 mm from the centre -> the vector back);
//   endInsertion:  after a success, the failed attempts are relabelled (p* − p_i, relabel.hpp) and
//                  learned incrementally: `bls` by Greville's update (eq. 17–20), `bls_rr` by the exact
//                  recursive ridge update; `bls_frozen` never learns after calibration.
#include "bls/broad_learning_system.hpp"
#include "tasks/peg_ring/correction_step.hpp"
#include "tasks/peg_ring/policy.hpp"

namespace tasks::peg_ring {

class BlsPolicy final : public Policy {
 public:
  BlsPolicy(const PolicySpec& spec, std::uint64_t seed);
  const char* name() const override { return policyTypeName(spec_.type); }
  void calibrate(const std::vector<LabelledSample>& samples) override;
  void beginInsertion(const Eigen::Vector2d& start_point_m) override { step_.begin(start_point_m); }
  Eigen::Vector2d nextPoint(const AttemptObservation& failed, int attempt) override;
  void endInsertion(const std::vector<AttemptObservation>& attempts, bool succeeded) override;
  /// Folds labelled samples into the model by the policy's update (what endInsertion does with the relabelled
  /// attempts; bls_frozen's endInsertion never calls it). No samples: nothing.
  void learn(const std::vector<LabelledSample>& samples);
  std::optional<Eigen::Vector2d> predictCorrection(const Wrench& wrench) const override;
  int modelSamples() const override { return static_cast<int>(model_.samples()); }
  int modelNewDirections() const override { return new_directions_; }
  const bls::BroadLearningSystem& model() const { return model_; }

 private:
  PolicySpec spec_;
  bls::BroadLearningSystem model_;
  CorrectionStep step_;
  int new_directions_ = 0;
};

}  // namespace tasks::peg_ring
