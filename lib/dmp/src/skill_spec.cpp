#include "dmp/skill_spec.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace dmp {
namespace {

bool allFinite(const Eigen::MatrixXd& m) { return m.allFinite(); }

}  // namespace

void checkSkill(const SkillSpec& spec) {
  const int D = spec.dimension();
  if (D < 1) throw std::invalid_argument("skill needs at least one dimension");
  if (!(spec.alpha > 0) || !std::isfinite(spec.alpha)) throw std::invalid_argument("alpha must be positive");
  if (!(spec.k > 0) || !std::isfinite(spec.k)) throw std::invalid_argument("k must be positive");
  if (!(spec.d > 0) || !std::isfinite(spec.d)) throw std::invalid_argument("d must be positive");
  if (!(spec.tau_s > 0) || !std::isfinite(spec.tau_s)) throw std::invalid_argument("tau_s must be positive");
  checkBasis(spec.basis);
  if (spec.weights.rows() != D || spec.weights.cols() != spec.basis.size())
    throw std::invalid_argument("weights must be " + std::to_string(D) + " x " + std::to_string(spec.basis.size()));
  if (!allFinite(spec.weights)) throw std::invalid_argument("weights must be finite");
  if (spec.demo_start.size() != D || spec.demo_goal.size() != D)
    throw std::invalid_argument("demo start and goal must have " + std::to_string(D) + " components");
  if (!allFinite(spec.demo_start) || !allFinite(spec.demo_goal))
    throw std::invalid_argument("demo start and goal must be finite");
}

}  // namespace dmp
