// §III.B.4: the label of failed attempt i is p* − p_i, the sum of the later moves.
#include "tasks/peg_ring/relabel.hpp"

#include <catch2/catch.hpp>

#include "common/random.hpp"

using tasks::peg_ring::relabelAttempts;
using tasks::peg_ring::relabelCorrections;

namespace {
std::vector<Eigen::Vector2d> randomPath(common::Random& rng, int n) {
  std::vector<Eigen::Vector2d> p(static_cast<std::size_t>(n));
  for (auto& x : p) x = {rng.normal(0.0, 0.003), rng.normal(0.0, 0.003)};
  return p;
}
}  // namespace

TEST_CASE("each relabelled correction is the sum of the moves that followed it") {
  common::Random rng(3);
  for (int n = 2; n < 12; ++n) {
    const auto p = randomPath(rng, n);
    const auto labels = relabelCorrections(p);
    REQUIRE(labels.size() == static_cast<std::size_t>(n - 1));
    for (int i = 0; i + 1 < n; ++i) {
      Eigen::Vector2d sum = Eigen::Vector2d::Zero();
      for (int j = i; j + 1 < n; ++j) sum += p[j + 1] - p[j];
      CHECK((labels[i] - sum).norm() < 1e-15);
      CHECK((p[i] + labels[i] - p.back()).norm() < 1e-15);  // applying the label lands on p*
    }
  }
}

TEST_CASE("relabelling is invariant to where the ring is") {
  common::Random rng(5);
  const auto p = randomPath(rng, 6);
  auto shifted = p;
  for (auto& x : shifted) x += Eigen::Vector2d(0.4, -1.3);
  const auto a = relabelCorrections(p), b = relabelCorrections(shifted);
  for (std::size_t i = 0; i < a.size(); ++i) CHECK((a[i] - b[i]).norm() < 1e-12);
}

TEST_CASE("a first-time success gives no training sample") {
  CHECK(relabelCorrections({}).empty());
  CHECK(relabelCorrections({Eigen::Vector2d(1, 2)}).empty());
  tasks::peg_ring::AttemptObservation only;
  CHECK(relabelAttempts({only}).empty());
}

TEST_CASE("relabelled samples keep each failed attempt's own wrench") {
  std::vector<tasks::peg_ring::AttemptObservation> attempts(4);
  for (int i = 0; i < 4; ++i) {
    attempts[i].point_m = Eigen::Vector2d(0.001 * i, -0.002 * i);
    attempts[i].wrench.setConstant(i + 1.0);
  }
  const auto s = relabelAttempts(attempts);
  REQUIRE(s.size() == 3);
  for (int i = 0; i < 3; ++i) {
    CHECK(s[i].wrench(0) == i + 1.0);
    CHECK((s[i].correction_m - (attempts[3].point_m - attempts[i].point_m)).norm() < 1e-15);
  }
}

TEST_CASE("an attempt the cell saw disturbed is not learned; its point still counts in the later labels") {
  std::vector<tasks::peg_ring::AttemptObservation> attempts(4);
  for (int i = 0; i < 4; ++i) {
    attempts[i].point_m = Eigen::Vector2d(0.001 * i, 0.003 * i * i);
    attempts[i].wrench.setConstant(i + 1.0);
  }
  attempts[1].disturbed = true;
  const auto s = relabelAttempts(attempts);
  REQUIRE(s.size() == 2);
  CHECK(s[0].wrench(0) == 1.0);
  CHECK(s[1].wrench(0) == 3.0);
  CHECK((s[0].correction_m - (attempts[3].point_m - attempts[0].point_m)).norm() < 1e-15);
  CHECK((s[1].correction_m - (attempts[3].point_m - attempts[2].point_m)).norm() < 1e-15);
}

TEST_CASE("with a located centre every label points at it, not at the successful point") {
  common::Random rng(11);
  for (int n = 1; n < 8; ++n) {
    std::vector<tasks::peg_ring::AttemptObservation> attempts(static_cast<std::size_t>(n));
    for (auto& a : attempts) a.point_m = {rng.normal(0.0, 0.003), rng.normal(0.0, 0.003)};
    const auto paper = relabelAttempts(attempts);
    attempts.back().located = true;
    attempts.back().located_centre_m = attempts.back().point_m + Eigen::Vector2d(0.0004, -0.0007);
    const auto located = relabelAttempts(attempts);
    REQUIRE(located.size() == paper.size());  // the same samples, other labels
    for (std::size_t i = 0; i < located.size(); ++i) {
      CHECK((attempts[i].point_m + located[i].correction_m - attempts.back().located_centre_m).norm() < 1e-15);
      CHECK((located[i].correction_m - paper[i].correction_m - Eigen::Vector2d(0.0004, -0.0007)).norm() < 1e-15);
    }
  }
}
