// The BLS policy on a synthetic contact model (no physics): calibration, relabelled learning, frozen.
#include "tasks/peg_ring/bls_policy.hpp"

#include <catch2/catch.hpp>

#include <Eigen/SVD>
#include <cmath>
#include <limits>

#include "bls/broad_learning_system.hpp"
#include "bls/greville.hpp"
#include "bls/penrose.hpp"
#include "common/random.hpp"
#include "tasks/peg_ring/spec.hpp"
#include "support/paths.hpp"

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
  tasks::peg_ring::PolicySpec spec;
  spec.bls.feature_windows = 4;
  spec.bls.nodes_per_window = 6;
  spec.bls.enhancement_nodes = 40;
  for (auto type : {tasks::peg_ring::PolicyType::Bls, tasks::peg_ring::PolicyType::BlsRecursiveRidge, tasks::peg_ring::PolicyType::BlsFrozen}) {
    INFO(tasks::peg_ring::policyTypeName(type));
    spec.type = type;
    auto policy = makePolicy(spec, 5);
    policy->calibrate(calibration(8, 0.002));
    CHECK(policy->modelSamples() == 8);
    const double before = heldOutError(*policy, 99);
    learn(*policy, 60, 17);
    const double after = heldOutError(*policy, 99);
    if (type == tasks::peg_ring::PolicyType::BlsFrozen) {
      CHECK(policy->modelSamples() == 8);
      CHECK(after == before);
    } else if (type == tasks::peg_ring::PolicyType::Bls) {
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
  tasks::peg_ring::PolicySpec spec;
  spec.type = tasks::peg_ring::PolicyType::Bls;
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

TEST_CASE("a bls correction that turns back is shortened: a bisection, not an oscillation across the hole") {
  // A frozen model calibrated to twice the true distance (the overshoot measured near the hole) jumps from
  // +1.5 mm to -1.5 mm and back for ever; clipping each reversal to half the previous step lands inside the
  // 1 mm capture radius.
  tasks::peg_ring::PolicySpec spec;
  spec.type = tasks::peg_ring::PolicyType::BlsFrozen;
  const auto attemptsToHole = [&](double ratio) {
    spec.reversal_step_ratio = ratio;
    BlsPolicy p(spec, 1);
    auto samples = calibration(8, 0.002);
    for (auto& s : samples) s.correction_m *= 2.0;
    p.calibrate(samples);
    Eigen::Vector2d point(0.0015, 0.0);
    p.beginInsertion(point);
    for (int k = 1; k <= 20; ++k) {
      if (point.norm() < 0.001) return k;
      point = p.nextPoint({point, syntheticWrench(point)}, k);
    }
    return 21;
  };
  CHECK(attemptsToHole(1.0) == 21);
  CHECK(attemptsToHole(0.5) <= 4);
}

static void checkGrevilleAgainstBatch(double tolerance, bool expect_new_directions) {
  // A BLS with the experiment's configuration (its 108 nodes) on what the policy feeds
  // it: per-newton contact wrenches, 8 calibration probes at 2 mm, then attempts at 1-5 mm labelled with the
  // vector to the hole off by up to the 1 mm clearance (as relabelled p* - p_i are), folded in row by row by
  // eq. 17-20. In exact arithmetic the first branch appends a and the second appends its projection a P onto
  // the row space of the rows before it (d^T = a A+ is the same for both), so the maintained A+ must be the
  // Moore-Penrose inverse of that projected matrix A~ and W = A~+ Y, first while N < k (wide), then past k.
  // The tolerance matters: these 6-D inputs lie on a 2-D family of offsets, so the features' singular values
  // decay without a gap. With a numerical tolerance (1e-10) rows down to |c| = 3e-9 |a| count as new
  // directions, A reaches kappa = 3.9e7 and the recursion, whose rounding grows like eps kappa^2 (0.34
  // here), is off the batch solve by 6e-4 (Penrose residual; measured). With coarser tolerances the admitted
  // directions keep kappa(A~) moderate and the recursion must agree with the batch solve to within
  // 100 eps kappa(A~)^2. (Between them, at 3e-3 or 1e-4, it is off by ~0.1: the recursion stores a, not
  // a P, for second-branch rows, so its later c = a - a P is taken against P = A+ A of a matrix that differs
  // from A~ by those rows' c; exact only while such c are 0 or no later row adds a direction.)
  const auto experiment = tasks::peg_ring::loadPegRingSpec(test_support::sourceDir() + "/experiments/peg_ring.json");
  bls::Config config = experiment.policy.bls;
  config.update = bls::UpdateMethod::greville;
  config.ridge = 0.0;  // Greville keeps A+ (no ridge): the initial weights must be A+ Y as well
  config.seed = 3;
  config.rank_tolerance = tolerance;
  const double tol = config.rank_tolerance;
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
  const Eigen::MatrixXd A = model.features(X);
  // The fit's pseudo-inverse is truncated at the same tolerance (complete orthogonal decomposition): A~ starts
  // as the matrix whose exact pseudo-inverse it is, and grows with the batch solve's branch decisions.
  const Eigen::MatrixXd fit_pinv = bls::pseudoInverse(A.topRows(n_cal), tol);  // what fit() computed
  Eigen::MatrixXd projected = bls::pseudoInverse(fit_pinv, 1e-12);
  const Eigen::Index initial_rank = Eigen::JacobiSVD<Eigen::MatrixXd>(projected).setThreshold(1e-12).rank();
  CHECK((model.weights() - fit_pinv * Y.topRows(n_cal)).norm() <= 1e-12 * model.weights().norm());
  int done = n_cal, new_directions = 0;
  for (const int upto : {n_cal + 20, n_total}) {
    for (; done < upto; ++done) {
      const Eigen::RowVectorXd a = A.row(done);
      const Eigen::RowVectorXd in_span = a * bls::pseudoInverse(projected, 1e-12) * projected;
      const double outside = (a - in_span).norm() / a.norm();
      // The recursion's own |c| differs from this one by rounding: a row this close to the threshold could
      // take the other branch there. None does on this data.
      REQUIRE(std::abs(std::log(outside / tol)) > 1e-6);
      projected.conservativeResize(done + 1, Eigen::NoChange);
      projected.row(done) = outside > tol ? a : in_span;
      new_directions += outside > tol ? 1 : 0;
      model.addSamples(X.row(done), Y.row(done));
    }
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(projected);
    const auto& sv = svd.singularValues();
    Eigen::Index rank = 0;
    while (rank < sv.size() && sv(rank) > 1e-12 * sv(0)) ++rank;
    const double kappa = sv(0) / sv(rank - 1), bound = 100 * std::numeric_limits<double>::epsilon() * kappa * kappa;
    const Eigen::MatrixXd batch = projected * (bls::pseudoInverse(projected, 1e-12) * Y.topRows(upto));
    // The model keeps G = A+ A+^T, not A+: G must be the batch A~+ A~+^T.
    const Eigen::MatrixXd pinv_projected = bls::pseudoInverse(projected, 1e-12);
    const Eigen::MatrixXd gram_batch = pinv_projected * pinv_projected.transpose();
    const double g_gap = (model.pinvGram() - gram_batch).norm() / gram_batch.norm();
    const double gap = (projected * model.weights() - batch).norm() / batch.norm();
    INFO(upto << " rows, " << k << " nodes, rank " << rank << " (initial " << initial_rank << ", " << new_directions << " new directions), kappa "
              << kappa << "; G gap to the batch " << g_gap << ", prediction gap to the batch solve " << gap
              << ", bound " << bound);
    CHECK((upto < k ? upto < k : upto > k));
    CHECK(g_gap <= bound);
    CHECK(gap <= bound);
    CHECK(bound < 1e-6);  // the check means something only while the data keep kappa moderate
  }
  CHECK((new_directions > 0) == expect_new_directions);
}

TEST_CASE("greville row updates on peg-ring shaped data keep the exact pseudo-inverse and its weights") {
  // The experiment's tolerance: measured rank 3 of the 8 probes, no row ever takes the first branch (the
  // model re-weights inside the calibration's row space), Penrose residual 1.5e-15.
  SECTION("the experiment's tolerance 0.02") { checkGrevilleAgainstBatch(0.02, false); }
  // Both branches: rank 7 -> 10 (3 new directions), kappa 2.0e3, Penrose residual 4.8e-11 (bound 9e-8).
  SECTION("tolerance 1e-3") { checkGrevilleAgainstBatch(1e-3, true); }
}

TEST_CASE("the search disk keeps the next point within search_radius_m of the start; off, it does not") {
  tasks::peg_ring::PolicySpec spec;
  spec.type = tasks::peg_ring::PolicyType::BlsFrozen;
  spec.reversal_step_ratio = 1.0;
  spec.search_radius_m = 0.001;
  auto samples = calibration(8, 0.002);
  for (auto& s : samples) s.correction_m *= 3.0;  // a model that overshoots by 3x
  for (bool clip : {true, false}) {
    INFO("search_disk_clip " << clip);
    spec.search_disk_clip = clip;
    BlsPolicy p(spec, 1);
    p.calibrate(samples);
    const Eigen::Vector2d start(0.003, 0.0);
    p.beginInsertion(start);
    const Eigen::Vector2d next = p.nextPoint({start, syntheticWrench(start)}, 1);
    if (clip)
      CHECK((next - start).norm() <= 0.001 + 1e-15);
    else
      CHECK((next - start).norm() > 0.002);
    tasks::peg_ring::PolicySpec tspec = spec;
    tspec.type = tasks::peg_ring::PolicyType::TorqueDirection;
    tspec.torque_step_m = 0.004;
    auto t = makePolicy(tspec, 1);
    t->calibrate(samples);
    t->beginInsertion(start);
    const Eigen::Vector2d tnext = t->nextPoint({start, syntheticWrench(start)}, 1);
    CHECK((tnext - start).norm() == Approx(clip ? 0.001 : 0.004));
  }
}
