#include "tasks/peg_ring/external_policy.hpp"

#include <stdexcept>

#include "tasks/peg_ring/relabel.hpp"

namespace tasks::peg_ring {
namespace {

// One per process: set by the embedding program before it plans a batch, inherited by the forked runs.
CorrectionModelFactory& factory() {
  static CorrectionModelFactory f;
  return f;
}

}  // namespace

void setCorrectionModelFactory(CorrectionModelFactory f) { factory() = std::move(f); }

bool hasCorrectionModelFactory() { return static_cast<bool>(factory()); }

std::unique_ptr<Policy> makeExternalPolicy(const PolicySpec& spec, std::uint64_t seed) {
  if (!factory()) throw std::logic_error("policy.type external: no correction model factory is installed");
  std::unique_ptr<CorrectionModel> model = factory()(spec, seed);
  if (!model) throw std::runtime_error("policy.type external: the factory made no model");
  return std::make_unique<ExternalPolicy>(spec, std::move(model));
}

ExternalPolicy::ExternalPolicy(const PolicySpec& spec, std::unique_ptr<CorrectionModel> model)
    : spec_(spec), model_(std::move(model)) {}

void ExternalPolicy::calibrate(const std::vector<LabelledSample>& samples) {
  model_->calibrate(samples);
  samples_ = static_cast<int>(samples.size());
}

void ExternalPolicy::endInsertion(const std::vector<AttemptObservation>& attempts, bool succeeded) {
  model_->endInsertion(succeeded, attempts);
  if (!succeeded) return;
  const auto samples = relabelAttempts(attempts);
  if (samples.empty()) return;
  model_->update(samples);
  samples_ += static_cast<int>(samples.size());
}

Eigen::Vector2d ExternalPolicy::nextPoint(const AttemptObservation& failed, int) {
  return step_.next(spec_, failed.point_m, model_->predict(failed.wrench));
}

}  // namespace tasks::peg_ring
