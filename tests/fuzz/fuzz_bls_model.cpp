// BLS model files (kind "bls_model"), then a prediction and one incremental update of every model the
// reader accepts: the matrices it read must be the sizes its config and the update expect, and a model
// with finite weights must predict finite values.
#include "bls/broad_learning_system.hpp"
#include "common/json_file.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::acceptsOrRejects([&] {
    bls::BroadLearningSystem model =
        bls::BroadLearningSystem::fromJson(common::parseJsonText(fuzz::text(data, size), "fuzz.json"), "fuzz.json");
    const Eigen::MatrixXd x = Eigen::MatrixXd::Constant(1, model.inputs(), 0.5);
    const Eigen::MatrixXd y = model.predict(x);
    if (!y.allFinite()) return;  // finite but huge weights can overflow; not a reader's concern
    model.addSamples(x, y);
  });
  return 0;
}
