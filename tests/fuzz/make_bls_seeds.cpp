// Writes the seed corpus of fuzz_bls_model: small models fitted and saved by the library itself, one per
// update method (no BLS model file is shipped). Usage: make_bls_seeds DIR
#include <iostream>

#include "bls/broad_learning_system.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: make_bls_seeds DIR\n";
    return 2;
  }
  const Eigen::MatrixXd x = Eigen::VectorXd::LinSpaced(6, -1.0, 1.0);
  const Eigen::MatrixXd y = x.array().square();
  for (const auto update : {bls::UpdateMethod::recursive_ridge, bls::UpdateMethod::greville}) {
    bls::Config config;
    config.feature_windows = 2;
    config.nodes_per_window = 2;
    config.enhancement_nodes = 3;
    config.update = update;
    bls::BroadLearningSystem model(config);
    model.fit(x, y);
    model.save(std::string(argv[1]) + "/" + bls::toString(update) + ".json");
  }
  return 0;
}
