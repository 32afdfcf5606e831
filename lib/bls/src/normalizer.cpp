#include "bls/normalizer.hpp"

#include <cmath>

namespace bls {

ZScore ZScore::fit(const Eigen::MatrixXd& X) {
  ZScore z;
  z.mean = X.colwise().mean();
  z.scale.resize(X.cols());
  for (Eigen::Index j = 0; j < X.cols(); ++j) {
    const double sd = std::sqrt((X.col(j).array() - z.mean(j)).square().mean());
    // A constant input (or a single sample) carries no scale; dividing by ~0 would amplify noise.
    z.scale(j) = sd > 1e-12 * (1.0 + std::abs(z.mean(j))) ? sd : 1.0;
  }
  return z;
}

ZScore ZScore::identity(Eigen::Index inputs) {
  return ZScore{Eigen::RowVectorXd::Zero(inputs), Eigen::RowVectorXd::Ones(inputs)};
}

void ZScore::apply(const Eigen::Ref<const Eigen::RowVectorXd>& x, Eigen::Ref<Eigen::VectorXd> out) const {
  out = ((x - mean).array() / scale.array()).transpose();
}

}  // namespace bls
