#pragma once
// Broad Learning System (Chen & Liu 2017; the paper's §II.C, eq. 14-20): random mapped feature nodes and
// enhancement nodes, output weights by ridge regression, and exact incremental learning of new samples and
// of new enhancement nodes. X and Y hold one sample per row; double precision throughout.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "bls/config.hpp"
#include "bls/greville.hpp"
#include "bls/node_layers.hpp"
#include "bls/normalizer.hpp"
#include "bls/recursive_ridge.hpp"
#include "common/json_file.hpp"

namespace bls {

struct FitSummary {
  Eigen::Index samples = 0;
  Eigen::Index nodes = 0;          ///< k = feature nodes + enhancement nodes
  bool wide = false;               ///< fewer samples than nodes: solved in the dual (N x N) form
  double training_rmse = 0.0;      ///< sqrt(mean over entries of (A W - Y)^2)
};

struct UpdateSummary {
  Eigen::Index rows = 0;            ///< samples (addSamples) or columns (addEnhancementNodes) folded in
  Eigen::Index new_directions = 0;  ///< greville: rows/columns that took the c != 0 branch of eq. 19
  Eigen::Index total_samples = 0;
  Eigen::Index nodes = 0;
};

class BroadLearningSystem {
 public:
  /// Throws std::invalid_argument if the config is invalid.
  explicit BroadLearningSystem(Config config);

  /// Draws the random weights, fits normalization, node scalings and the ridge output weights on (X, Y),
  /// replacing any previous model. X: N x d inputs, Y: N x q targets, N >= 1, all finite.
  FitSummary fit(const Eigen::MatrixXd& X, const Eigen::MatrixXd& Y);
  /// N x q predictions. Requires a fitted model with matching input width.
  Eigen::MatrixXd predict(const Eigen::MatrixXd& X) const;
  /// Incremental learning of new samples by Config::update (see greville.hpp and recursive_ridge.hpp).
  UpdateSummary addSamples(const Eigen::MatrixXd& X, const Eigen::MatrixXd& Y);
  /// Adds a new group of m enhancement nodes (the original BLS's second incremental form), updating the
  /// output weights exactly over all samples seen so far. Needs Config::keep_samples (std::logic_error otherwise).
  UpdateSummary addEnhancementNodes(int m);

  /// Writes the model as JSON of kind "bls_model" (atomically). Doubles round-trip exactly.
  void save(const std::string& path) const;
  /// Reads a model written by save(); throws common::InputError naming the file and key on bad input.
  static BroadLearningSystem load(const std::string& path);
  static BroadLearningSystem fromJson(const common::Json& document, const std::string& file);
  common::Json toJson() const;

  /// The node matrix A = [Z | H] (N x k) of the samples X under the stored model.
  Eigen::MatrixXd features(const Eigen::MatrixXd& X) const;

  bool fitted() const { return fitted_; }
  const Config& config() const { return config_; }
  Eigen::Index inputs() const { return normalizer_.inputs(); }
  Eigen::Index outputs() const { return weights_.cols(); }
  Eigen::Index featureNodes() const;
  Eigen::Index nodes() const;  ///< k = feature nodes + enhancement nodes
  Eigen::Index samples() const { return samples_; }  ///< samples learned so far (kept or not)
  const Eigen::MatrixXd& weights() const { return weights_; }  ///< k x q
  /// Every sample learned so far (inputs and targets), in order; empty unless Config::keep_samples.
  const Eigen::MatrixXd& sampleInputs() const { return samples_x_; }
  const Eigen::MatrixXd& sampleTargets() const { return samples_y_; }
  /// greville only: P = A+ A and G = A+ A+^T of the maintained pseudo-inverse (see greville.hpp).
  Eigen::MatrixXd pinvTimesA() const { return greville_.pinvTimesA(); }
  Eigen::MatrixXd pinvGram() const { return greville_.pinvGram(); }
  /// recursive_ridge only: P = (A^T A + lambda I)^-1.
  Eigen::MatrixXd inverseGram() const { return ridge_.inverseGram(); }

  const ZScore& normalizer() const { return normalizer_; }
  const std::vector<FeatureWindow>& featureWindows() const { return windows_; }
  const std::vector<EnhancementGroup>& enhancementGroups() const { return groups_; }

 private:
  BroadLearningSystem() = default;
  struct Workspace;  // per-call scratch vectors, so const methods stay thread-compatible
  void checkInput(const Eigen::MatrixXd& X, const char* what) const;
  void checkTargets(const Eigen::MatrixXd& X, const Eigen::MatrixXd& Y, const char* what) const;
  /// Feature nodes Z of one sample into z (featureNodes() entries).
  void featureRow(const Eigen::Ref<const Eigen::RowVectorXd>& x, Workspace& ws, Eigen::Ref<Eigen::VectorXd> z) const;
  /// The node row a = [z; h] of one sample under the current layers (nodes() entries).
  void nodeRow(const Eigen::Ref<const Eigen::RowVectorXd>& x, Workspace& ws, Eigen::Ref<Eigen::VectorXd> a) const;
  Eigen::MatrixXd featureMatrix(const Eigen::MatrixXd& X) const;  ///< Z of every row of X
  Eigen::MatrixXd groupMatrix(const EnhancementGroup& group, const Eigen::MatrixXd& Z) const;
  EnhancementGroup drawEnhancementGroup(int m, const Eigen::MatrixXd& Z, std::uint64_t group_index) const;
  void appendSamples(const Eigen::MatrixXd& X, const Eigen::MatrixXd& Y);

  Config config_;
  bool fitted_ = false;
  ZScore normalizer_;
  std::vector<FeatureWindow> windows_;
  std::vector<EnhancementGroup> groups_;
  Eigen::MatrixXd weights_;    ///< k x q
  Eigen::Index samples_ = 0;
  Eigen::MatrixXd samples_x_;  ///< keep_samples: every sample's inputs (needed to add enhancement nodes later)
  Eigen::MatrixXd samples_y_;
  GrevilleState greville_;     ///< update == greville
  RecursiveRidge ridge_;       ///< update == recursive_ridge
};

}  // namespace bls
