// The "bls_model" JSON file: everything needed to predict bit-identically and to keep learning exactly.
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>

#include "bls/broad_learning_system.hpp"
#include "common/atomic_file.hpp"

namespace bls {
namespace {

// Version 2 keeps greville's k x k state (P = A+ A, G = A+ A+^T) instead of A+ (k x N), and the samples only
// when config.keep_samples. Version 1 files (every sample and A+) are still read: P and G follow from them.
constexpr int kFormatVersion = 2;

common::Json matrixToJson(const Eigen::MatrixXd& M) {
  common::Json rows = common::Json::array();
  for (Eigen::Index i = 0; i < M.rows(); ++i) {
    common::Json row = common::Json::array();
    for (Eigen::Index j = 0; j < M.cols(); ++j) row.push_back(M(i, j));
    rows.push_back(std::move(row));
  }
  return rows;
}

common::Json vectorToJson(const Eigen::VectorXd& v) {
  common::Json a = common::Json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) a.push_back(v(i));
  return a;
}

// An array of `rows` arrays of `cols` finite numbers (a negative count accepts any).
Eigen::MatrixXd readMatrix(const common::JsonReader& r, const std::string& key, Eigen::Index rows, Eigen::Index cols) {
  const common::Json& j = r.raw(key);
  if (!j.is_array()) throw r.error(key, std::string("expected an array of rows, found ") + common::jsonTypeName(j));
  if (rows >= 0 && static_cast<Eigen::Index>(j.size()) != rows)
    throw r.error(key, "expected " + std::to_string(rows) + " rows, found " + std::to_string(j.size()));
  const Eigen::Index n = static_cast<Eigen::Index>(j.size());
  Eigen::Index m = cols;
  if (m < 0) m = n > 0 && j[0].is_array() ? static_cast<Eigen::Index>(j[0].size()) : 0;
  Eigen::MatrixXd M(n, m);
  for (Eigen::Index i = 0; i < n; ++i) {
    const common::Json& row = j[static_cast<std::size_t>(i)];
    const std::string where = key + "[" + std::to_string(i) + "]";
    if (!row.is_array() || static_cast<Eigen::Index>(row.size()) != m)
      throw r.error(where, "expected an array of " + std::to_string(m) + " numbers");
    for (Eigen::Index c = 0; c < m; ++c) {
      const common::Json& v = row[static_cast<std::size_t>(c)];
      if (!v.is_number() || !std::isfinite(v.get<double>()))
        throw r.error(where + "[" + std::to_string(c) + "]", "expected a finite number");
      M(i, c) = v.get<double>();
    }
  }
  return M;
}

}  // namespace

common::Json BroadLearningSystem::toJson() const {
  if (!fitted_) throw std::logic_error("BroadLearningSystem::toJson: model is not fitted");
  common::Json doc;
  doc["kind"] = "bls_model";
  doc["format_version"] = kFormatVersion;
  doc["config"] = configToJson(config_);
  doc["normalizer"] = {{"mean", vectorToJson(normalizer_.mean.transpose())},
                       {"scale", vectorToJson(normalizer_.scale.transpose())}};
  common::Json windows = common::Json::array();
  for (const auto& w : windows_)
    windows.push_back({{"weights_t", matrixToJson(w.weights_t)}, {"low", vectorToJson(w.low)},
                       {"range", vectorToJson(w.range)}});
  doc["feature_windows"] = std::move(windows);
  common::Json groups = common::Json::array();
  for (const auto& g : groups_) groups.push_back({{"weights_t", matrixToJson(g.weights_t)}, {"scale", g.scale}});
  doc["enhancement_groups"] = std::move(groups);
  doc["weights"] = matrixToJson(weights_);
  doc["samples_seen"] = samples_;
  if (config_.keep_samples)
    doc["samples"] = {{"inputs", matrixToJson(samples_x_)}, {"targets", matrixToJson(samples_y_)}};
  if (config_.update == UpdateMethod::greville) {
    doc["pinv_times_a"] = matrixToJson(greville_.pinvTimesA());
    doc["pinv_gram"] = matrixToJson(greville_.pinvGram());
  } else
    doc["inverse_gram"] = matrixToJson(ridge_.inverseGram());
  return doc;
}

void BroadLearningSystem::save(const std::string& path) const { common::writeFileAtomic(path, toJson().dump() + "\n"); }

BroadLearningSystem BroadLearningSystem::load(const std::string& path) {
  return fromJson(common::readJsonFile(path), path);
}

BroadLearningSystem BroadLearningSystem::fromJson(const common::Json& document, const std::string& file) {
  const common::JsonReader r(document, file);
  if (r.string("kind") != "bls_model") throw r.error("kind", "expected \"bls_model\"");
  const auto version = r.integer("format_version");
  if (version != 1 && version != kFormatVersion)
    throw r.error("format_version", "unsupported version (this build reads 1 and " + std::to_string(kFormatVersion) + ")");
  BroadLearningSystem m;
  m.config_ = configFromJson(r.object("config"));
  if (version == 1) {
    if (r.object("config").has("keep_samples")) throw r.error("config.keep_samples", "not a key of version 1 files");
    m.config_.keep_samples = true;  // version 1 kept every sample: the model can still add nodes
  }
  const common::JsonReader norm = r.object("normalizer");
  m.normalizer_.mean = norm.vector("mean").transpose();
  const Eigen::Index d = m.normalizer_.mean.size();
  if (d < 1) throw norm.error("mean", "expected at least one input");
  m.normalizer_.scale = norm.vector("scale", static_cast<int>(d)).transpose();
  if ((m.normalizer_.scale.array() <= 0.0).any()) throw norm.error("scale", "expected positive numbers");
  norm.finish();
  // The matrices must be the ones the config describes: fit() draws feature_windows windows of
  // nodes_per_window nodes and a first enhancement group of enhancement_nodes (later groups are added).
  const auto windows = r.objects("feature_windows");
  if (windows.size() != static_cast<std::size_t>(m.config_.feature_windows))
    throw r.error("feature_windows", "expected " + std::to_string(m.config_.feature_windows) +
                                         " windows (config.feature_windows), found " + std::to_string(windows.size()));
  for (const auto& w : windows) {
    FeatureWindow win;
    win.weights_t = readMatrix(w, "weights_t", -1, d + 1);
    const int n = static_cast<int>(win.weights_t.rows());
    if (n != m.config_.nodes_per_window)
      throw w.error("weights_t", "expected " + std::to_string(m.config_.nodes_per_window) +
                                     " rows (config.nodes_per_window), found " + std::to_string(n));
    win.low = w.vector("low", n);
    win.range = w.vector("range", n);
    if ((win.range.array() <= 0.0).any()) throw w.error("range", "expected positive numbers");
    w.finish();
    m.windows_.push_back(std::move(win));
  }
  const Eigen::Index nf = m.featureNodes();
  const auto groups = r.objects("enhancement_groups");
  const Eigen::Index first_group = groups.empty() ? 0 : readMatrix(groups.front(), "weights_t", -1, nf + 1).rows();
  if (first_group != m.config_.enhancement_nodes)
    throw r.error("enhancement_groups", "the first group has " + std::to_string(first_group) +
                                            " nodes, config.enhancement_nodes is " +
                                            std::to_string(m.config_.enhancement_nodes));
  for (const auto& g : groups) {
    EnhancementGroup group;
    group.weights_t = readMatrix(g, "weights_t", -1, nf + 1);
    group.scale = g.positive("scale");
    g.finish();
    m.groups_.push_back(std::move(group));
  }
  const Eigen::Index k = m.nodes();
  m.weights_ = readMatrix(r, "weights", k, -1);
  if (m.weights_.cols() < 1) throw r.error("weights", "expected at least one output");
  if (m.config_.keep_samples) {
    const common::JsonReader samples = r.object("samples");
    m.samples_x_ = readMatrix(samples, "inputs", -1, d);
    m.samples_y_ = readMatrix(samples, "targets", m.samples_x_.rows(), m.weights_.cols());
    samples.finish();
  } else {
    if (r.has("samples")) throw r.error("samples", "present, but config.keep_samples is false");
    m.samples_x_.resize(0, d);
    m.samples_y_.resize(0, m.weights_.cols());
  }
  if (version == 1) {
    m.samples_ = m.samples_x_.rows();
  } else {
    m.samples_ = r.integerInRange("samples_seen", 1, std::numeric_limits<long long>::max());
    if (m.config_.keep_samples && m.samples_ != m.samples_x_.rows())
      throw r.error("samples_seen", "expected " + std::to_string(m.samples_x_.rows()) + " (the stored samples)");
  }
  m.fitted_ = true;
  if (m.config_.update == UpdateMethod::greville) {
    if (version == 1) {
      const Eigen::MatrixXd pinv = readMatrix(r, "pseudo_inverse", k, m.samples_x_.rows());
      m.greville_ = GrevilleState::fromPseudoInverse(m.features(m.samples_x_), pinv);
    } else {
      m.greville_ = GrevilleState(readMatrix(r, "pinv_times_a", k, k), readMatrix(r, "pinv_gram", k, k));
    }
  } else {
    m.ridge_ = RecursiveRidge(readMatrix(r, "inverse_gram", k, k));
  }
  r.finish();
  return m;
}

}  // namespace bls
