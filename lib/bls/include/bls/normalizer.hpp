#pragma once
// Per-input z-score fitted on the initial data: the wrench mixes N and N·m, whose scales differ by ~10x.
#include <Eigen/Core>

namespace bls {

struct ZScore {
  Eigen::RowVectorXd mean;  ///< per input
  Eigen::RowVectorXd scale; ///< per input standard deviation (population), 1 where an input is constant

  /// Fits mean and standard deviation column-wise; N >= 1 rows.
  static ZScore fit(const Eigen::MatrixXd& X);
  /// Mean 0 and scale 1: apply() copies its input (Config::standardize_inputs = false).
  static ZScore identity(Eigen::Index inputs);
  /// (x - mean) / scale for one sample (a row of inputs), written into `out`.
  void apply(const Eigen::Ref<const Eigen::RowVectorXd>& x, Eigen::Ref<Eigen::VectorXd> out) const;
  Eigen::Index inputs() const { return mean.size(); }
};

}  // namespace bls
