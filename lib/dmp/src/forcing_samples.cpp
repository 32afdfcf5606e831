#include "forcing_samples.hpp"

#include <Eigen/Cholesky>
#include <cmath>

namespace dmp::detail {

ForcingData buildForcingData(const SkillSpec& spec, const std::vector<PreparedDemo>& demos,
                             const std::vector<Eigen::MatrixXd>& transforms) {
  ForcingData data;
  data.dimension = spec.dimension();
  data.transforms = transforms;
  const BasisEvaluator basis(spec.basis);
  std::vector<double> phi(basis.maxWindow());
  for (std::size_t i = 0; i < demos.size(); ++i) {
    const PreparedDemo& demo = demos[i];
    const double tau = demo.duration_s;
    for (Eigen::Index t = 0; t < demo.t_s.size(); ++t) {
      ForcingSample sample;
      sample.demo = static_cast<int>(i);
      sample.s = std::exp(-spec.alpha * demo.t_s(t) / tau);
      sample.window = basis.evaluate(sample.s, phi.data());
      sample.phi_offset = static_cast<int>(data.phi.size());
      data.phi.insert(data.phi.end(), phi.begin(), phi.begin() + sample.window.count);
      sample.target = tau * tau * demo.acceleration.col(t) - spec.k * (demo.goal - demo.position.col(t)) +
                      spec.d * tau * demo.velocity.col(t);
      data.samples.push_back(std::move(sample));
    }
  }
  return data;
}

Eigen::MatrixXd fitLwr(const SkillSpec& spec, const ForcingData& data) {
  // Schaal's LWR weights each sample by the raw (unnormalized) psi_l. Its overall scale cancels in the
  // per-basis solve, so psi_l is shifted by its largest value over the data to avoid underflow.
  const int D = data.dimension, N = spec.basis.size();
  Eigen::MatrixXd weights = Eigen::MatrixXd::Zero(D, N);
  std::vector<double> exponents(data.samples.size());
  for (int l = 0; l < N; ++l) {
    const double c = spec.basis.centers(l), h = spec.basis.widths(l);
    double min_exponent = INFINITY;
    for (std::size_t t = 0; t < data.samples.size(); ++t) {
      const double delta = data.samples[t].s - c;
      exponents[t] = h * delta * delta;
      min_exponent = std::min(min_exponent, exponents[t]);
    }
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(D, D);
    Eigen::VectorXd b = Eigen::VectorXd::Zero(D);
    for (std::size_t t = 0; t < data.samples.size(); ++t) {
      const double psi = std::exp(min_exponent - exponents[t]);
      if (psi < 1e-300) continue;
      const ForcingSample& sample = data.samples[t];
      const Eigen::MatrixXd& M = data.transforms[sample.demo];
      A += psi * sample.s * sample.s * M.transpose() * M;
      b += psi * sample.s * M.transpose() * sample.target;
    }
    // A tiny ridge keeps dimensions that no demo excites (a singular M) at zero instead of NaN.
    A.diagonal().array() += 1e-12 * (A.trace() / D + 1e-300);
    weights.col(l) = A.ldlt().solve(b);
  }
  return weights;
}

}  // namespace dmp::detail
