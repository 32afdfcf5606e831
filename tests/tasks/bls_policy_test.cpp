// The BLS policy on a synthetic contact model (no physics): calibration, relabelled learning, frozen.
#include "tasks/peg_ring/bls_policy.hpp"

#include <catch2/catch.hpp>

#include "bls/broad_learning_system.hpp"
#include "bls/greville.hpp"
#include "bls/penrose.hpp"
#include "common/random.hpp"
#include "tasks/experiment_spec.hpp"

using namespace tasks::peg_ring;

namespace {

// A smooth stand-in for the contact wrench at offset e (m) of the peg from the hole: the torque turns
// with the direction of e and both halves saturate with |e|, as a peg resting on the ring's rim does.
Wrench syntheticWrench(const Eigen::Vector2d& e) {
  const double r = e.norm();
  const Eigen::Vector2d dir = r > 0 ? Eigen::Vector2d(e / r) : Eigen::Vector2d::UnitX();
  const double mag = std::tanh(r / 0.002);
  Wrench w;
  w << -3 * mag * dir.x(), -3 * mag * dir.y(), -8 - 2 * mag, 0.15 * mag * dir.y(), -0.15 * mag * dir.x(), 0.0;
  return w;
}

std::vector<LabelledSample> calibration(int k, double radius) {
  std::vector<LabelledSample> s;
  for (int i = 0; i < k; ++i) {
    const double a = 2 * M_PI * i / k;
    const Eigen::Vector2d e = radius * Eigen::Vector2d(std::cos(a), std::sin(a));
    s.push_back({syntheticWrench(e), -e});
  }
  return s;
}

double heldOutError(const Policy& p, std::uint64_t seed) {
  common::Random rng(seed);
  double sum = 0;
  for (int i = 0; i < 200; ++i) {
    const double r = 0.001 + 0.004 * rng.uniform(0, 1), a = 2 * M_PI * rng.uniform(0, 1);
    const Eigen::Vector2d e = r * Eigen::Vector2d(std::cos(a), std::sin(a));
    sum += (*p.predictCorrection(syntheticWrench(e)) + e).norm();
  }
  return sum / 200;
}

// Insertions against the synthetic model: success when within 1 mm of the hole at the origin.
void learn(Policy& p, int insertions, std::uint64_t seed) {
  common::Random rng(seed);
  for (int n = 0; n < insertions; ++n) {
    const double r = 0.001 + 0.004 * rng.uniform(0, 1), a = 2 * M_PI * rng.uniform(0, 1);
    Eigen::Vector2d point = r * Eigen::Vector2d(std::cos(a), std::sin(a));
    p.beginInsertion(point);
    std::vector<AttemptObservation> attempts;
    bool ok = false;
    for (int k = 1; k <= 30 && !ok; ++k) {
      attempts.push_back({point, syntheticWrench(point)});
      ok = point.norm() < 0.001;
      if (!ok) point = p.nextPoint(attempts.back(), k);
    }
    p.endInsertion(attempts, ok);
  }
}

}  // namespace

TEST_CASE("bls policies learn from relabelled attempts and the frozen one does not") {
  tasks::PolicySpec spec;
  spec.bls.feature_windows = 4;
  spec.bls.nodes_per_window = 6;
  spec.bls.enhancement_nodes = 40;
  for (auto type : {tasks::PolicyType::Bls, tasks::PolicyType::BlsRecursiveRidge, tasks::PolicyType::BlsFrozen}) {
    INFO(tasks::policyTypeName(type));
    spec.type = type;
    auto policy = makePolicy(spec, 5);
    policy->calibrate(calibration(8, 0.002));
    CHECK(policy->modelSamples() == 8);
    const double before = heldOutError(*policy, 99);
    learn(*policy, 60, 17);
    const double after = heldOutError(*policy, 99);
    if (type == tasks::PolicyType::BlsFrozen) {
      CHECK(policy->modelSamples() == 8);
      CHECK(after == before);
    } else if (type == tasks::PolicyType::Bls) {
      // Greville's update is exact minimum-norm interpolation (no ridge): on nearly collinear wrenches with
      // label noise it may get worse, not better (see results/peg_ring/README.md). It must stay finite.
      CHECK(policy->modelSamples() > 8);
      CHECK(std::isfinite(after));
    } else {
      CHECK(policy->modelSamples() > 8);
      // Labels carry the slack of the hole (p* is anywhere within the 1 mm clearance), so the gain is modest.
      CHECK(after < 0.95 * before);
    }
  }
}

TEST_CASE("the bls policy's step follows its prediction and is clipped") {
  tasks::PolicySpec spec;
  spec.type = tasks::PolicyType::Bls;
  spec.max_correction_m = 0.001;
  BlsPolicy p(spec, 1);
  p.calibrate(calibration(8, 0.002));
  const Eigen::Vector2d at(0.01, 0.02);
  p.beginInsertion(at);
  const Wrench w = syntheticWrench({0.003, 0});
  const Eigen::Vector2d next = p.nextPoint({at, w}, 1);
  CHECK((next - at).norm() <= 0.001 + 1e-15);
  CHECK((next - at).normalized().dot(p.predictCorrection(w)->normalized()) > 1 - 1e-12);
}

TEST_CASE("greville row updates on peg-ring shaped data keep the exact pseudo-inverse and its weights") {
  // A BLS with the experiment's node functions on what the policy feeds it: per-newton contact wrenches,
  // 8 calibration probes at 2 mm, then attempts at 1-5 mm labelled with the vector to the hole off by up to
  // the 1 mm clearance (as relabelled p* - p_i are), folded in row by row by eq. 17-20. With ridge 0 and a
  // numerical branch tolerance the maintained A+ must be the Moore-Penrose inverse of the stored A and its
  // predictions those of the batch minimum-norm solution A+ Y: first while N < k (wide), then past k (tall).
  // 19 nodes, not the experiment's 108: on these 6-D inputs the 108 nodes span only ~19 directions above
  // 1e-6 sigma_max (~35 above 1e-9), and with a numerical branch tolerance eq. 19's c+ = c / |c|^2 then
  // amplifies rounding by up to 1e9 (measured: prediction gap to the batch solve 1e15). That is why the
  // experiment runs Greville with rank_tolerance = 0.02; 19 nodes keep the algebra itself checkable.
  const auto experiment = tasks::loadExperimentSpec(std::string(SKILL_SOURCE_DIR) + "/experiments/peg_ring.json");
  bls::Config config = experiment.policy.bls;
  config.feature_windows = 1;
  config.nodes_per_window = 7;
  config.enhancement_nodes = 12;
  config.update = bls::UpdateMethod::greville;
  config.ridge = 0.0;
  config.rank_tolerance = 1e-10;
  config.seed = 3;
  common::Random rng(21);
  const auto row = [](const Eigen::Vector2d& e) {
    const Wrench w = syntheticWrench(e);
    return Eigen::RowVectorXd((w / std::max(1.0, w.head<3>().norm())).transpose());
  };
  const auto disk = [&](double r_min, double r_max) {
    const double r = std::sqrt(r_min * r_min + (r_max * r_max - r_min * r_min) * rng.uniform());
    return Eigen::Vector2d(r * rng.unitCircle());
  };
  const int n_cal = 8, n_total = 8 + 200;
  Eigen::MatrixXd X(n_total, 6), Y(n_total, 2);
  for (int i = 0; i < n_total; ++i) {
    const Eigen::Vector2d e = i < n_cal ? Eigen::Vector2d(0.002 * std::cos(i * M_PI / 4), 0.002 * std::sin(i * M_PI / 4))
                                        : disk(0.001, 0.005);
    X.row(i) = row(e);
    Y.row(i) = (-e + (i < n_cal ? Eigen::Vector2d::Zero() : disk(0.0, 0.001))).transpose();
  }
  bls::BroadLearningSystem model(config);
  model.fit(X.topRows(n_cal), Y.topRows(n_cal));
  const Eigen::Index k = model.nodes();
  int done = n_cal;
  for (const int upto : {14, n_total}) {
    for (; done < upto; ++done) model.addSamples(X.row(done), Y.row(done));
    const Eigen::MatrixXd A = model.trainingMatrix();
    INFO(A.rows() << " rows, " << k << " nodes");
    CHECK((upto == 14 ? A.rows() < k : A.rows() > k));
    CHECK((A - model.features(X.topRows(upto))).cwiseAbs().maxCoeff() <= 1e-12);
    const double penrose = bls_test::penroseResidual(A, model.pseudoInverse());
    const Eigen::MatrixXd batch = A * (bls::pseudoInverse(A, 1e-12) * Y.topRows(upto));
    const double gap = (A * model.weights() - batch).norm() / batch.norm();
    INFO("Penrose residual " << penrose << ", prediction gap to the batch solve " << gap);
    CHECK(penrose <= 1e-5);  // measured 1.3e-6 (wide) and 2.4e-6 (tall)
    CHECK(gap <= 1e-6);      // measured 2.2e-7 and 8.6e-8
  }
}
