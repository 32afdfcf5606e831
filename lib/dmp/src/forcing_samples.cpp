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
  std::size_t total = 0;
  for (const PreparedDemo& demo : demos) total += static_cast<std::size_t>(demo.t_s.size());
  data.samples.reserve(total);  // reserved: growing these copied ~0.3 MB per fit
  data.phi.reserve(total * static_cast<std::size_t>(basis.maxWindow()));
  data.targets.resize(data.dimension, static_cast<Eigen::Index>(total));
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
      data.targets.col(static_cast<Eigen::Index>(data.samples.size())) =
          tau * tau * demo.acceleration.col(t) - spec.k * (demo.goal - demo.position.col(t)) +
          spec.d * tau * demo.velocity.col(t);
      data.samples.push_back(sample);
    }
  }
  return data;
}

Eigen::MatrixXd fitLwr(const SkillSpec& spec, const ForcingData& data) {
  // Schaal's LWR weights each sample by the raw (unnormalized) psi_l. Its overall scale cancels in the
  // per-basis solve, so psi_l is shifted by its largest value over the data to avoid underflow, and
  // samples more than exp(-40) below that maximum are skipped. Only the bases in a sample's window
  // (those within exp(-40) of the sample's own basis) are visited: about 17 per sample, not N.
  const int D = data.dimension, N = spec.basis.size();
  const auto n = data.samples.size();
  const auto demos = data.transforms.size();
  const double* centers = spec.basis.centers.data();
  const double* widths = spec.basis.widths.data();
  // Per sample s M^T f, per demo M^T M: the per-basis sums are then plain weighted sums.
  Eigen::MatrixXd mtf(D, static_cast<Eigen::Index>(n));
  std::vector<Eigen::MatrixXd> mtm;
  for (const auto& M : data.transforms) mtm.push_back(M.transpose() * M);
  for (std::size_t t = 0; t < n; ++t) {
    const ForcingSample& sample = data.samples[t];
    const auto k = static_cast<Eigen::Index>(t);
    mtf.col(k).noalias() = data.transforms[sample.demo].transpose() * data.targets.col(k);
    mtf.col(k) *= sample.s;
  }
  // psi_l(s_t) for every basis l in the window of sample t, laid out like data.phi.
  std::vector<double> psi(data.phi.size());
  std::vector<double> min_exponent(static_cast<std::size_t>(N), INFINITY);
  for (const ForcingSample& sample : data.samples)
    for (int j = 0; j < sample.window.count; ++j) {
      const int l = sample.window.first + j;
      const double delta = sample.s - centers[l];
      double& e = psi[static_cast<std::size_t>(sample.phi_offset + j)];
      e = widths[l] * delta * delta;
      min_exponent[static_cast<std::size_t>(l)] = std::min(min_exponent[static_cast<std::size_t>(l)], e);
    }
  for (const ForcingSample& sample : data.samples)
    for (int j = 0; j < sample.window.count; ++j) {
      double& e = psi[static_cast<std::size_t>(sample.phi_offset + j)];
      e = min_exponent[static_cast<std::size_t>(sample.window.first + j)] - e;
    }
  expBatch(psi.data(), static_cast<int>(psi.size()));
  const double min_psi = std::exp(-40.0);
  std::vector<double> demo_mass(static_cast<std::size_t>(N) * demos, 0.0);  // sum psi s^2 per basis and demo
  Eigen::MatrixXd B = Eigen::MatrixXd::Zero(D, N);                           // sum psi s M^T f per basis
  for (std::size_t t = 0; t < n; ++t) {
    const ForcingSample& sample = data.samples[t];
    const double s2 = sample.s * sample.s;
    const double* f = mtf.data() + static_cast<std::ptrdiff_t>(t) * D;
    for (int j = 0; j < sample.window.count; ++j) {
      const double p = psi[static_cast<std::size_t>(sample.phi_offset + j)];
      if (p < min_psi) continue;
      const int l = sample.window.first + j;
      demo_mass[static_cast<std::size_t>(l) * demos + static_cast<std::size_t>(sample.demo)] += p * s2;
      double* b = B.data() + static_cast<std::ptrdiff_t>(l) * D;
      for (int r = 0; r < D; ++r) b[r] += p * f[r];
    }
  }
  Eigen::MatrixXd weights = Eigen::MatrixXd::Zero(D, N);
  Eigen::MatrixXd A(D, D);
  for (int l = 0; l < N; ++l) {
    A.setZero();
    for (std::size_t i = 0; i < demos; ++i) A += demo_mass[static_cast<std::size_t>(l) * demos + i] * mtm[i];
    // A tiny ridge keeps dimensions that no demo excites (a singular M) at zero instead of NaN.
    A.diagonal().array() += 1e-12 * (A.trace() / D + 1e-300);
    weights.col(l) = A.ldlt().solve(B.col(l));
  }
  return weights;
}

}  // namespace dmp::detail
