#include "tasks/peg_ring/policy.hpp"
#include <cmath>

#include "tasks/peg_ring/search_policies.hpp"

namespace tasks::peg_ring {

Eigen::Vector2d clipCorrection(const Eigen::Vector2d& correction_m, double max_length_m) {
  const double n = correction_m.norm();
  if (!std::isfinite(n)) return Eigen::Vector2d::Zero();
  return n > max_length_m ? Eigen::Vector2d(correction_m * (max_length_m / n)) : correction_m;
}

std::unique_ptr<Policy> makePolicy(const PolicySpec& spec, std::uint64_t seed) {
  switch (spec.type) {
    case PolicyType::Spiral: return std::make_unique<SpiralPolicy>(spec);
    case PolicyType::Random: return std::make_unique<RandomPolicy>(spec, seed);
    default: break;
  }
  throw common::InputError({"", 0, 0, "policy.type"},
                           std::string("policy '") + policyTypeName(spec.type) + "' needs lib/bls, not built yet");
}

}  // namespace tasks::peg_ring
