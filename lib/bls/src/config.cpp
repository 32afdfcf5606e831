#include "bls/config.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "common/enum_names.hpp"

namespace bls {
namespace {

constexpr common::EnumNames<UpdateMethod, 2> kUpdateMethodNames{
    {{UpdateMethod::greville, "greville"}, {UpdateMethod::recursive_ridge, "recursive_ridge"}}};

}  // namespace

const char* toString(UpdateMethod method) { return common::enumName(kUpdateMethodNames, method); }

UpdateMethod updateMethodFromString(const std::string& name) {
  return common::parseEnumOrThrow(kUpdateMethodNames, name, "bls update method");
}

void Config::validate() const {
  const auto fail = [](const std::string& what) { throw std::invalid_argument("bls::Config::" + what); };
  if (feature_windows < 1) fail("feature_windows must be >= 1");
  if (nodes_per_window < 1) fail("nodes_per_window must be >= 1");
  if (enhancement_nodes < 0) fail("enhancement_nodes must be >= 0");
  if (static_cast<double>(feature_windows) * nodes_per_window + enhancement_nodes > kMaxTotalNodes)
    fail("feature_windows * nodes_per_window + enhancement_nodes must be <= " + std::to_string(kMaxTotalNodes));
  if (!(shrink > 0.0) || !std::isfinite(shrink)) fail("shrink must be finite and > 0");
  if (!(ridge >= 0.0) || !std::isfinite(ridge)) fail("ridge must be finite and >= 0");
  if (update == UpdateMethod::recursive_ridge && !(ridge > 0.0))
    fail("ridge must be > 0 for update recursive_ridge (P = (A^T A + ridge I)^-1 must exist)");
  if (!(lasso_weight >= 0.0) || !std::isfinite(lasso_weight)) fail("lasso_weight must be finite and >= 0");
  if (lasso_iterations < 1) fail("lasso_iterations must be >= 1");
  if (!(rank_tolerance > 0.0 && rank_tolerance < 1.0)) fail("rank_tolerance must be in (0, 1)");
}

Config configFromJson(const common::JsonReader& reader) {
  Config c;
  c.feature_windows = static_cast<int>(reader.integerInRange("feature_windows", 1, 100000, c.feature_windows));
  c.nodes_per_window = static_cast<int>(reader.integerInRange("nodes_per_window", 1, 100000, c.nodes_per_window));
  c.enhancement_nodes =
      static_cast<int>(reader.integerInRange("enhancement_nodes", 0, 1000000, c.enhancement_nodes));
  c.shrink = reader.positive("shrink", c.shrink);
  c.ridge = reader.nonNegative("ridge", c.ridge);
  if (reader.has("seed")) {
    const common::Json& seed = reader.raw("seed");
    if (!seed.is_number_unsigned() && !(seed.is_number_integer() && seed.get<long long>() >= 0))
      throw reader.error("seed", "expected a non-negative integer");
    c.seed = seed.get<std::uint64_t>();
  }
  c.standardize_inputs = reader.boolean("standardize_inputs", c.standardize_inputs);
  c.update = common::readEnum(reader, "update", kUpdateMethodNames, c.update);
  c.sparse_autoencoder = reader.boolean("sparse_autoencoder", c.sparse_autoencoder);
  c.lasso_weight = reader.nonNegative("lasso_weight", c.lasso_weight);
  c.lasso_iterations = static_cast<int>(reader.integerInRange("lasso_iterations", 1, 100000, c.lasso_iterations));
  c.rank_tolerance = reader.inRange("rank_tolerance", 1e-300, 0.5, c.rank_tolerance);
  c.keep_samples = reader.boolean("keep_samples", c.keep_samples);
  reader.finish();
  // Checked before anything is built: a batch must refuse a model that cannot fit before it writes.
  const double nodes = static_cast<double>(c.feature_windows) * c.nodes_per_window + c.enhancement_nodes;
  if (nodes > kMaxTotalNodes) {
    std::ostringstream msg;
    msg << "feature_windows x nodes_per_window + enhancement_nodes = " << nodes << " nodes: the model's N x N matrices "
        << "would take " << nodes * nodes * 8.0 << " bytes each; at most " << kMaxTotalNodes << " nodes ("
        << kMaxTotalNodes * kMaxTotalNodes * 8.0 / 1e9 << " GB)";
    throw reader.error(c.enhancement_nodes > c.feature_windows * 1.0 * c.nodes_per_window ? "enhancement_nodes"
                                                                                          : "nodes_per_window",
                       msg.str());
  }
  try {
    c.validate();
  } catch (const std::invalid_argument& e) {
    throw reader.error("", e.what());
  }
  return c;
}

common::Json configToJson(const Config& c) {
  return common::Json{{"feature_windows", c.feature_windows},
                      {"nodes_per_window", c.nodes_per_window},
                      {"enhancement_nodes", c.enhancement_nodes},
                      {"shrink", c.shrink},
                      {"ridge", c.ridge},
                      {"seed", c.seed},
                      {"standardize_inputs", c.standardize_inputs},
                      {"update", toString(c.update)},
                      {"sparse_autoencoder", c.sparse_autoencoder},
                      {"lasso_weight", c.lasso_weight},
                      {"lasso_iterations", c.lasso_iterations},
                      {"rank_tolerance", c.rank_tolerance},
                      {"keep_samples", c.keep_samples}};
}

}  // namespace bls
