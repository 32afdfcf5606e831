#include "tasks/peg_ring/policy.hpp"
#include <cmath>
#include <stdexcept>

#include "tasks/peg_ring/bls_policy.hpp"
#include "tasks/peg_ring/external_policy.hpp"
#include "tasks/peg_ring/reference_policies.hpp"
#include "tasks/peg_ring/search_policies.hpp"

namespace tasks::peg_ring {

Eigen::Vector2d clipCorrection(const Eigen::Vector2d& correction_m, double max_length_m) {
  const double n = correction_m.norm();
  if (!std::isfinite(n)) return Eigen::Vector2d::Zero();
  return n > max_length_m ? Eigen::Vector2d(correction_m * (max_length_m / n)) : correction_m;
}

std::unique_ptr<Policy> makePolicy(const PolicySpec& spec, std::uint64_t seed,
                                   std::function<Eigen::Vector2d()> true_centre) {
  switch (spec.type) {
    case PolicyType::Spiral: return std::make_unique<SpiralPolicy>(spec);
    case PolicyType::Random: return std::make_unique<RandomPolicy>(spec, seed);
    case PolicyType::Bls:
    case PolicyType::BlsRecursiveRidge:
    case PolicyType::BlsFrozen: return std::make_unique<BlsPolicy>(spec, seed);
    case PolicyType::TorqueDirection: return std::make_unique<TorqueDirectionPolicy>(spec);
    case PolicyType::Oracle:
      if (!true_centre) throw std::logic_error("the oracle policy needs the ring's true centre");
      return std::make_unique<OraclePolicy>(std::move(true_centre));
    case PolicyType::External: return makeExternalPolicy(spec, seed);
  }
  throw std::logic_error("unknown policy type");
}

}  // namespace tasks::peg_ring
