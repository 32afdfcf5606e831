#pragma once
// Static description of a Broad Learning System: sizes, regularization, randomness, incremental method.
#include <cstdint>
#include <string>

#include "common/json_file.hpp"

namespace bls {

/// How addSamples() folds new rows into the output weights.
enum class UpdateMethod {
  /// The paper's eq. 17-20: Greville's row update of the Moore-Penrose pseudo-inverse A+ of the stored
  /// feature matrix A, one row at a time. Keeps A (N x k) and A+ (k x N): O(N k) per row.
  greville,
  /// The exact recursive ridge (block RLS / Woodbury) update. Keeps P = (A^T A + lambda I)^-1 (k x k) and
  /// no feature matrix: O(k^2) per row, independent of N. The answer equals a batch ridge refit.
  recursive_ridge,
};

const char* toString(UpdateMethod method);
/// Throws std::invalid_argument for anything but "greville" and "recursive_ridge".
UpdateMethod updateMethodFromString(const std::string& name);

/// Sizes and hyper-parameters. The defaults suit the peg-ring policy: a 6-D wrench in, a 2-D correction
/// out, 8-16 initial samples (fewer samples than nodes: the wide case, where the ridge term decides the
/// answer), then a few samples per success over thousands of updates. See lib/bls/README.md.
/// Total nodes N (feature plus enhancement) a model may have: its N x N matrices (P of the recursive
/// update, A^T A) are 3.2 GB each at this size. configFromJson and Config::validate refuse more.
inline constexpr int kMaxTotalNodes = 20000;

struct Config {
  int feature_windows = 10;    ///< n in eq. 14: groups of mapped feature nodes
  int nodes_per_window = 10;   ///< feature nodes per group
  int enhancement_nodes = 200; ///< m in eq. 15 (of the initial enhancement group)
  double shrink = 0.8;         ///< s: enhancement inputs are scaled so that max |ZW_e + b_e| = s on the training data
  double ridge = 1e-2;         ///< lambda in W = (A^T A + lambda I)^-1 A^T Y; >= 0 (0 = minimum-norm least squares)
  std::uint64_t seed = 1;      ///< seeds the common::Random streams that draw every random weight
  /// z-score each input on the fit() data (mean 0, standard deviation 1) before the feature mapping, so
  /// inputs of different units weigh alike; false feeds them as given (for inputs already scaled).
  bool standardize_inputs = true;
  UpdateMethod update = UpdateMethod::recursive_ridge;
  /// Fine-tune each feature window by the original BLS's sparse autoencoder (lasso solved by ADMM).
  bool sparse_autoencoder = true;
  double lasso_weight = 1e-3;  ///< mu in min 0.5 |A1 x - H1|^2 + mu |x|_1
  int lasso_iterations = 50;   ///< ADMM iterations (rho = 1), as in the original BLS code
  /// Greville branch choice: a new row a is "in the row space" of A when |a - a A+ A| <= tol |a|;
  /// the same relative threshold ranks the initial pseudo-inverse (complete orthogonal decomposition).
  double rank_tolerance = 1e-8;
  /// Keep every sample's inputs and targets (N x (d + q) doubles). Only addEnhancementNodes() needs them: new
  /// nodes are evaluated on every sample seen. Off, the model's memory does not grow with the samples.
  bool keep_samples = false;

  /// Throws std::invalid_argument naming the first bad field.
  void validate() const;
};

/// Reads a Config from a JSON object (keys = field names, "update" as a string); unknown keys are errors.
Config configFromJson(const common::JsonReader& reader);
common::Json configToJson(const Config& config);

}  // namespace bls
