#include "forcing_samples.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

#include "fast_exp.hpp"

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
  // per-basis solve, so psi_l is shifted by its largest value over the data to avoid underflow, and
  // samples more than exp(-40) below that maximum are skipped.
  const int D = data.dimension, N = spec.basis.size();
  const auto n = data.samples.size();
  Eigen::MatrixXd weights = Eigen::MatrixXd::Zero(D, N);
  // Per sample s M^T f, per demo M^T M: the per-basis sums are then plain weighted sums.
  Eigen::MatrixXd mtf(D, static_cast<Eigen::Index>(n));
  std::vector<Eigen::MatrixXd> mtm;
  for (const auto& M : data.transforms) mtm.push_back(M.transpose() * M);
  for (std::size_t t = 0; t < n; ++t) {
    const ForcingSample& sample = data.samples[t];
    mtf.col(static_cast<Eigen::Index>(t)) = sample.s * (data.transforms[sample.demo].transpose() * sample.target);
  }
  std::vector<double> exponents(n), demo_mass(data.transforms.size());
  Eigen::MatrixXd A(D, D);
  Eigen::VectorXd b(D);
  for (int l = 0; l < N; ++l) {
    const double c = spec.basis.centers(l), h = spec.basis.widths(l);
    double min_exponent = INFINITY;
    for (std::size_t t = 0; t < n; ++t) {
      const double delta = data.samples[t].s - c;
      exponents[t] = h * delta * delta;
      min_exponent = std::min(min_exponent, exponents[t]);
    }
    b.setZero();
    std::fill(demo_mass.begin(), demo_mass.end(), 0.0);
    for (std::size_t t = 0; t < n; ++t) {
      const double gap = min_exponent - exponents[t];
      if (gap < -40.0) continue;
      const double psi = fastExpNonPositive(gap);
      const ForcingSample& sample = data.samples[t];
      demo_mass[sample.demo] += psi * sample.s * sample.s;
      b += psi * mtf.col(static_cast<Eigen::Index>(t));
    }
    A.setZero();
    for (std::size_t i = 0; i < mtm.size(); ++i) A += demo_mass[i] * mtm[i];
    // A tiny ridge keeps dimensions that no demo excites (a singular M) at zero instead of NaN.
    A.diagonal().array() += 1e-12 * (A.trace() / D + 1e-300);
    weights.col(l) = A.ldlt().solve(b);
  }
  return weights;
}

}  // namespace dmp::detail
