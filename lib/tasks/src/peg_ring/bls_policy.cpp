#include "tasks/peg_ring/bls_policy.hpp"

#include <algorithm>
#include <stdexcept>

#include "tasks/peg_ring/input_map.hpp"
#include "tasks/peg_ring/relabel.hpp"

namespace tasks::peg_ring {
namespace {

bls::Config configFor(const PolicySpec& spec, std::uint64_t seed) {
  bls::Config c = spec.bls;
  c.seed = seed;
  c.update = spec.type == PolicyType::BlsRecursiveRidge ? bls::UpdateMethod::recursive_ridge
                                                        : bls::UpdateMethod::greville;
  // The tool_frame and contact_polar maps are on fixed physical scales: no z-score fitted on the probes.
  if (inputMapFromName(spec.inputs) != InputMap::Raw) c.standardize_inputs = false;
  return c;
}

Eigen::VectorXd policyInput(const Wrench& w, const PolicySpec& spec) {
  return mapInputs(w, inputMapFromName(spec.inputs), spec.input_scaling, spec.tool_tip_in_sensor_m);
}

void toRows(const std::vector<LabelledSample>& samples, const PolicySpec& spec, Eigen::MatrixXd& X,
            Eigen::MatrixXd& Y) {
  X.resize(static_cast<Eigen::Index>(samples.size()), inputDimension(inputMapFromName(spec.inputs)));
  Y.resize(static_cast<Eigen::Index>(samples.size()), 2);
  for (std::size_t i = 0; i < samples.size(); ++i) {
    X.row(static_cast<Eigen::Index>(i)) = policyInput(samples[i].wrench, spec).transpose();
    Y.row(static_cast<Eigen::Index>(i)) = samples[i].correction_m.transpose();
  }
}

}  // namespace

BlsPolicy::BlsPolicy(const PolicySpec& spec, std::uint64_t seed) : spec_(spec), model_(configFor(spec, seed)) {}

void BlsPolicy::calibrate(const std::vector<LabelledSample>& samples) {
  if (samples.empty()) throw std::invalid_argument("BLS policy: no calibration samples");
  Eigen::MatrixXd X, Y;
  toRows(samples, spec_, X, Y);
  model_.fit(X, Y);
}

Eigen::Vector2d BlsPolicy::nextPoint(const AttemptObservation& failed, int) {
  return step_.next(spec_, failed.point_m, *predictCorrection(failed.wrench));
}

void BlsPolicy::endInsertion(const std::vector<AttemptObservation>& attempts, bool succeeded) {
  if (!succeeded || spec_.type == PolicyType::BlsFrozen) return;
  learn(relabelAttempts(attempts));
}

void BlsPolicy::learn(const std::vector<LabelledSample>& samples) {
  if (samples.empty()) return;
  Eigen::MatrixXd X, Y;
  toRows(samples, spec_, X, Y);
  new_directions_ += static_cast<int>(model_.addSamples(X, Y).new_directions);
}

std::optional<Eigen::Vector2d> BlsPolicy::predictCorrection(const Wrench& wrench) const {
  const Eigen::MatrixXd y = model_.predict(policyInput(wrench, spec_).transpose());
  return Eigen::Vector2d(y(0, 0), y(0, 1));
}

}  // namespace tasks::peg_ring
