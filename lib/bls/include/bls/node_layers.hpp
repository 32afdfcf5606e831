#pragma once
// The two random node layers of a BLS (paper eq. 14 and 15), as static parameters fitted at training time
// and reused unchanged at prediction. Each evaluates one sample at a time, so that a sample's features are
// bit-identical whether it is evaluated alone or in a batch (the stored A is reproducible exactly).
#include <Eigen/Core>

namespace bls {

/// One window of mapped feature nodes (eq. 14, phi = identity followed by the stored range scaling):
///   z = (W^T [x~; 0.1] - low) ./ range
/// where x~ is the z-scored input, 0.1 the original BLS's bias input, and low/range the per-node minimum and
/// range on the training data (range 1 where a node is constant), so training features lie in [0, 1].
struct FeatureWindow {
  Eigen::MatrixXd weights_t;  ///< nodes x (inputs + 1): W^T, last column multiplies the bias input 0.1
  Eigen::VectorXd low;        ///< nodes
  Eigen::VectorXd range;      ///< nodes, > 0

  Eigen::Index nodes() const { return weights_t.rows(); }
};

/// One group of enhancement nodes (eq. 15): h = tanh(scale * W^T [z; 0.1]) with W^T of orthonormal rows
/// (or columns) and scale = s / max |W^T [z; 0.1]| over the training data.
struct EnhancementGroup {
  Eigen::MatrixXd weights_t;  ///< nodes x (feature nodes + 1)
  double scale = 1.0;

  Eigen::Index nodes() const { return weights_t.rows(); }
};

/// The bias input appended to every layer input, as in the original BLS code.
inline constexpr double kBiasInput = 0.1;

}  // namespace bls
