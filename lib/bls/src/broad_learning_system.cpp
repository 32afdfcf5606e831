#include "bls/broad_learning_system.hpp"

#include <Eigen/QR>
#include <cmath>
#include <stdexcept>

#include "bls/sparse_autoencoder.hpp"
#include "common/random.hpp"

namespace bls {

struct BroadLearningSystem::Workspace {
  Eigen::VectorXd xb;  ///< [z-scored x; 0.1]
  Eigen::VectorXd zb;  ///< [z; 0.1]
};

namespace {

// Uniform in [-1, 1), column by column. Each enhancement group draws from its own stream
// (common::mixSeed(seed, group)), so adding nodes after save/load is deterministic without storing
// generator state.
Eigen::MatrixXd randomMatrix(Eigen::Index rows, Eigen::Index cols, common::Random& rng) {
  Eigen::MatrixXd M(rows, cols);
  for (Eigen::Index j = 0; j < cols; ++j)
    for (Eigen::Index i = 0; i < rows; ++i) M(i, j) = rng.uniform(-1.0, 1.0);
  return M;
}

// Orthonormal columns when tall, orthonormal rows when wide (MATLAB's orth, as in the original BLS).
Eigen::MatrixXd orthonormalize(const Eigen::MatrixXd& M) {
  if (M.rows() >= M.cols()) {
    const Eigen::HouseholderQR<Eigen::MatrixXd> qr(M);
    return qr.householderQ() * Eigen::MatrixXd::Identity(M.rows(), M.cols());
  }
  const Eigen::HouseholderQR<Eigen::MatrixXd> qr(M.transpose());
  return (qr.householderQ() * Eigen::MatrixXd::Identity(M.cols(), M.rows())).transpose();
}

void evalGroup(const EnhancementGroup& g, const Eigen::VectorXd& zb, Eigen::Ref<Eigen::VectorXd> h) {
  h.noalias() = g.weights_t * zb;
  h = (g.scale * h.array()).tanh().matrix();
}

bool allFinite(const Eigen::MatrixXd& M) { return M.allFinite(); }

}  // namespace

BroadLearningSystem::BroadLearningSystem(Config config) : config_(config) { config_.validate(); }

Eigen::Index BroadLearningSystem::featureNodes() const {
  Eigen::Index n = 0;
  for (const auto& w : windows_) n += w.nodes();
  return n;
}

Eigen::Index BroadLearningSystem::nodes() const {
  Eigen::Index k = featureNodes();
  for (const auto& g : groups_) k += g.nodes();
  return k;
}

void BroadLearningSystem::checkInput(const Eigen::MatrixXd& X, const char* what) const {
  if (!fitted_) throw std::logic_error(std::string("BroadLearningSystem::") + what + ": model is not fitted");
  if (X.cols() != inputs())
    throw std::invalid_argument(std::string("BroadLearningSystem::") + what + ": X has " +
                                std::to_string(X.cols()) + " columns, the model " + std::to_string(inputs()) +
                                " inputs");
  if (!allFinite(X)) throw std::invalid_argument(std::string("BroadLearningSystem::") + what + ": X is not finite");
}

void BroadLearningSystem::checkTargets(const Eigen::MatrixXd& X, const Eigen::MatrixXd& Y, const char* what) const {
  if (Y.rows() != X.rows() || Y.cols() != outputs())
    throw std::invalid_argument(std::string("BroadLearningSystem::") + what + ": Y must be " +
                                std::to_string(X.rows()) + " x " + std::to_string(outputs()));
  if (!allFinite(Y)) throw std::invalid_argument(std::string("BroadLearningSystem::") + what + ": Y is not finite");
}

void BroadLearningSystem::featureRow(const Eigen::Ref<const Eigen::RowVectorXd>& x, Workspace& ws,
                                     Eigen::Ref<Eigen::VectorXd> z) const {
  const Eigen::Index d = inputs();
  ws.xb.resize(d + 1);
  normalizer_.apply(x, ws.xb.head(d));
  ws.xb(d) = kBiasInput;
  Eigen::Index offset = 0;
  for (const auto& w : windows_) {
    auto zi = z.segment(offset, w.nodes());
    zi.noalias() = w.weights_t * ws.xb;
    zi = ((zi - w.low).array() / w.range.array()).matrix();
    offset += w.nodes();
  }
}

void BroadLearningSystem::nodeRow(const Eigen::Ref<const Eigen::RowVectorXd>& x, Workspace& ws,
                                  Eigen::Ref<Eigen::VectorXd> a) const {
  const Eigen::Index nf = featureNodes();
  ws.zb.resize(nf + 1);
  featureRow(x, ws, ws.zb.head(nf));
  ws.zb(nf) = kBiasInput;
  a.head(nf) = ws.zb.head(nf);
  Eigen::Index offset = nf;
  for (const auto& g : groups_) {
    evalGroup(g, ws.zb, a.segment(offset, g.nodes()));
    offset += g.nodes();
  }
}

Eigen::MatrixXd BroadLearningSystem::featureMatrix(const Eigen::MatrixXd& X) const {
  Workspace ws;
  Eigen::MatrixXd Zt(featureNodes(), X.rows());  // column per sample: contiguous writes
  for (Eigen::Index i = 0; i < X.rows(); ++i) featureRow(X.row(i), ws, Zt.col(i));
  return Zt.transpose();
}

Eigen::MatrixXd BroadLearningSystem::groupMatrix(const EnhancementGroup& group, const Eigen::MatrixXd& Z) const {
  Eigen::MatrixXd Ht(group.nodes(), Z.rows());
  Eigen::VectorXd zb(Z.cols() + 1);
  for (Eigen::Index i = 0; i < Z.rows(); ++i) {
    zb.head(Z.cols()) = Z.row(i).transpose();
    zb(Z.cols()) = kBiasInput;
    evalGroup(group, zb, Ht.col(i));
  }
  return Ht.transpose();
}

Eigen::MatrixXd BroadLearningSystem::features(const Eigen::MatrixXd& X) const {
  checkInput(X, "features");
  Workspace ws;
  Eigen::MatrixXd At(nodes(), X.rows());
  for (Eigen::Index i = 0; i < X.rows(); ++i) nodeRow(X.row(i), ws, At.col(i));
  return At.transpose();
}

EnhancementGroup BroadLearningSystem::drawEnhancementGroup(int m, const Eigen::MatrixXd& Z,
                                                           std::uint64_t group_index) const {
  common::Random rng(common::mixSeed(config_.seed, group_index));
  EnhancementGroup g;
  g.weights_t = orthonormalize(randomMatrix(Z.cols() + 1, m, rng)).transpose();
  g.scale = 1.0;
  // scale = s / max |W^T [z; 0.1]| over the samples: tanh then works in its graded range, not saturated.
  Eigen::VectorXd zb(Z.cols() + 1), t(m);
  double max_abs = 0.0;
  for (Eigen::Index i = 0; i < Z.rows(); ++i) {
    zb.head(Z.cols()) = Z.row(i).transpose();
    zb(Z.cols()) = kBiasInput;
    t.noalias() = g.weights_t * zb;
    max_abs = std::max(max_abs, t.cwiseAbs().maxCoeff());
  }
  g.scale = config_.shrink / (max_abs > 1e-300 ? max_abs : 1.0);
  return g;
}

FitSummary BroadLearningSystem::fit(const Eigen::MatrixXd& X, const Eigen::MatrixXd& Y) {
  if (X.rows() < 1 || X.cols() < 1 || Y.cols() < 1)
    throw std::invalid_argument("BroadLearningSystem::fit: need at least one sample, one input and one output");
  if (Y.rows() != X.rows()) throw std::invalid_argument("BroadLearningSystem::fit: X and Y row counts differ");
  if (!allFinite(X) || !allFinite(Y)) throw std::invalid_argument("BroadLearningSystem::fit: X or Y is not finite");
  const Eigen::Index N = X.rows(), d = X.cols();
  normalizer_ = config_.standardize_inputs ? ZScore::fit(X) : ZScore::identity(d);
  windows_.clear();
  groups_.clear();
  Eigen::MatrixXd H1(N, d + 1);  // [x~, 0.1] per sample
  for (Eigen::Index i = 0; i < N; ++i) {
    Eigen::VectorXd xb(d);
    normalizer_.apply(X.row(i), xb);
    H1.row(i).head(d) = xb.transpose();
  }
  H1.col(d).setConstant(kBiasInput);
  common::Random rng(config_.seed);
  for (int w = 0; w < config_.feature_windows; ++w) {
    FeatureWindow win;
    const Eigen::MatrixXd W_random = randomMatrix(d + 1, config_.nodes_per_window, rng);
    if (config_.sparse_autoencoder) {
      // Sparse autoencoder: with A1 = H1 W_random scaled per node to [-1, 1], find sparse x such that
      // A1 x ~ H1 (the features reconstruct the input), and use x^T as the window's weights.
      Eigen::MatrixXd A1 = H1 * W_random;
      for (Eigen::Index j = 0; j < A1.cols(); ++j) {
        const double lo = A1.col(j).minCoeff(), hi = A1.col(j).maxCoeff();
        const double span = hi - lo > 1e-12 ? hi - lo : 1.0;
        A1.col(j) = ((A1.col(j).array() - lo) * (2.0 / span) - 1.0).matrix();
      }
      win.weights_t = lassoAdmm(A1, H1, config_.lasso_weight, config_.lasso_iterations);
    } else {
      win.weights_t = W_random.transpose();
    }
    const Eigen::MatrixXd T = H1 * win.weights_t.transpose();  // only to find each node's training range
    win.low = T.colwise().minCoeff().transpose();
    win.range = (T.colwise().maxCoeff().transpose() - win.low);
    for (Eigen::Index j = 0; j < win.range.size(); ++j)
      if (!(win.range(j) > 1e-12 * (1.0 + std::abs(win.low(j))))) win.range(j) = 1.0;
    windows_.push_back(std::move(win));
  }
  fitted_ = true;  // the layers are complete enough to evaluate features
  if (config_.enhancement_nodes > 0)
    groups_.push_back(drawEnhancementGroup(config_.enhancement_nodes, featureMatrix(X), 0));

  const Eigen::MatrixXd A = features(X);  // the same per-sample path as prediction: bit-identical rows
  weights_ = ridgeSolve(A, Y, config_.ridge, config_.rank_tolerance);
  samples_ = N;
  samples_x_ = config_.keep_samples ? X : Eigen::MatrixXd(0, d);
  samples_y_ = config_.keep_samples ? Y : Eigen::MatrixXd(0, Y.cols());
  if (config_.update == UpdateMethod::greville) {
    greville_ = GrevilleState::fromPseudoInverse(A, bls::pseudoInverse(A, config_.rank_tolerance));
    ridge_ = RecursiveRidge();
  } else {
    ridge_ = RecursiveRidge(ridgeInverseGram(A, config_.ridge));
    greville_ = GrevilleState();
  }
  FitSummary s;
  s.samples = N;
  s.nodes = A.cols();
  s.wide = N < A.cols();
  s.training_rmse = std::sqrt((A * weights_ - Y).squaredNorm() / static_cast<double>(Y.size()));
  return s;
}

Eigen::MatrixXd BroadLearningSystem::predict(const Eigen::MatrixXd& X) const { return features(X) * weights_; }

void BroadLearningSystem::appendSamples(const Eigen::MatrixXd& X, const Eigen::MatrixXd& Y) {
  samples_ += X.rows();
  if (!config_.keep_samples) return;
  const Eigen::Index N = samples_x_.rows();
  samples_x_.conservativeResize(N + X.rows(), Eigen::NoChange);
  samples_y_.conservativeResize(N + Y.rows(), Eigen::NoChange);
  samples_x_.bottomRows(X.rows()) = X;
  samples_y_.bottomRows(Y.rows()) = Y;
}

UpdateSummary BroadLearningSystem::addSamples(const Eigen::MatrixXd& X, const Eigen::MatrixXd& Y) {
  checkInput(X, "addSamples");
  checkTargets(X, Y, "addSamples");
  UpdateSummary s;
  s.rows = X.rows();
  const Eigen::MatrixXd Ax = features(X);
  if (config_.update == UpdateMethod::greville) {
    for (Eigen::Index i = 0; i < Ax.rows(); ++i)
      if (greville_.appendRow(Ax.row(i).transpose(), Y.row(i), weights_, config_.rank_tolerance))
        ++s.new_directions;
  } else {
    ridge_.appendRows(Ax, Y, weights_);
  }
  appendSamples(X, Y);
  s.total_samples = samples();
  s.nodes = nodes();
  return s;
}

UpdateSummary BroadLearningSystem::addEnhancementNodes(int m) {
  if (!fitted_) throw std::logic_error("BroadLearningSystem::addEnhancementNodes: model is not fitted");
  if (m < 1) throw std::invalid_argument("BroadLearningSystem::addEnhancementNodes: m must be >= 1");
  if (!config_.keep_samples)
    throw std::logic_error("BroadLearningSystem::addEnhancementNodes: the model keeps no samples "
                           "(config.keep_samples = false), and new nodes are evaluated on every sample");
  UpdateSummary s;
  s.rows = m;
  const Eigen::MatrixXd Z = featureMatrix(samples_x_);
  EnhancementGroup group = drawEnhancementGroup(m, Z, groups_.size());
  const Eigen::MatrixXd H = groupMatrix(group, Z);
  if (config_.update == UpdateMethod::greville) {
    // The column update starts from the pseudo-inverse of every sample's row (the O(N k^2) step the paper's
    // column form needs anyway, since it works on A), then the compact row state is rebuilt from the result.
    Eigen::MatrixXd A = features(samples_x_);
    Eigen::MatrixXd A_pinv = bls::pseudoInverse(A, config_.rank_tolerance);
    for (Eigen::Index j = 0; j < H.cols(); ++j)
      if (appendColumn(A, A_pinv, H.col(j), samples_y_, weights_, config_.rank_tolerance)) ++s.new_directions;
    greville_ = GrevilleState::fromPseudoInverse(A, A_pinv);
  } else {
    ridge_.appendColumns(features(samples_x_), H, samples_y_, config_.ridge, weights_);
  }
  groups_.push_back(std::move(group));
  s.total_samples = samples();
  s.nodes = nodes();
  return s;
}

}  // namespace bls
