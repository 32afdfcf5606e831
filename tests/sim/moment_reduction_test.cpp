// The reduction that carries a landed crescent on fewer solver points (lib/sim/src/moment_reduction.hpp):
// whatever the points, the kept ones are a subset with non-negative weights and the same moments of order
// 0 to 2; at most 6 stay; a set of mirror pairs entered as pairs keeps at most 4 of them (the moments of a
// symmetric set span 4 dimensions), so the reduced set is symmetric too.
#include <catch2/catch.hpp>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "../../lib/sim/src/moment_reduction.hpp"

namespace {

using sim::detail::kMomentCount;
using sim::detail::MomentAtom;

/// A small deterministic stream in [0, 1) (the test needs no particular distribution).
struct MrStream {
  std::uint64_t state;
  double next() {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(state >> 11) * 0x1.0p-53;
  }
};

std::array<double, kMomentCount> mrTotals(const MomentAtom* atoms, int n) {
  std::array<double, kMomentCount> t{};
  for (int a = 0; a < n; ++a)
    for (int k = 0; k < kMomentCount; ++k) t[static_cast<std::size_t>(k)] += atoms[a].weight * atoms[a].moments[k];
  return t;
}

MomentAtom mrPoint(double x, double y, double weight, int index) {
  MomentAtom a;
  sim::detail::pointMoments(x, y, a.moments);
  a.weight = weight;
  a.index = index;
  return a;
}

}  // namespace

TEST_CASE("moment reduction keeps the moments of order 0 to 2 on at most 6 of the points", "[sim][flat_face]") {
  MrStream rng{42};
  for (int trial = 0; trial < 200; ++trial) {
    const int n = 1 + trial % 40;
    std::vector<MomentAtom> atoms;
    for (int i = 0; i < n; ++i) atoms.push_back(mrPoint(2 * rng.next() - 1, 2 * rng.next() - 1, rng.next() + 1e-3, i));
    const std::vector<MomentAtom> before = atoms;
    const auto expected = mrTotals(before.data(), n);
    const int kept = sim::detail::reduceToSecondMoments(atoms.data(), n);
    INFO("trial " << trial << ": " << n << " points, " << kept << " kept");
    CHECK(kept <= std::min(n, kMomentCount));
    CHECK(kept >= std::min(n, 1));
    const auto got = mrTotals(atoms.data(), kept);
    for (int k = 0; k < kMomentCount; ++k)
      CHECK(got[static_cast<std::size_t>(k)] == Approx(expected[static_cast<std::size_t>(k)]).margin(1e-9));
    for (int a = 0; a < kept; ++a) {
      const MomentAtom& atom = atoms[static_cast<std::size_t>(a)];
      CHECK(atom.weight > 0);
      REQUIRE(atom.index >= 0);
      REQUIRE(atom.index < n);
      if (a > 0) CHECK(atom.index > atoms[static_cast<std::size_t>(a - 1)].index);  // order of entry kept
      for (int k = 0; k < kMomentCount; ++k)  // each kept atom is one of the points, moved only in weight
        CHECK(atom.moments[k] == before[static_cast<std::size_t>(atom.index)].moments[k]);
    }
  }
}

TEST_CASE("moment reduction of mirror pairs keeps at most 4 pairs", "[sim][flat_face]") {
  // Points of a crescent-like arc band about an axis at 0.7 rad, entered as mirror pairs (equal weights):
  // the pair's mean moments have no odd part across the axis.
  MrStream rng{7};
  const double axis = 0.7;
  for (int trial = 0; trial < 50; ++trial) {
    std::vector<MomentAtom> atoms;
    for (int i = 0; i < 16; ++i) {
      const double rho = 0.8 + 0.2 * rng.next(), off = 1.2 * rng.next(), weight = rng.next() + 1e-3;
      const MomentAtom p = mrPoint(rho * std::cos(axis + off), rho * std::sin(axis + off), weight, i);
      const MomentAtom q = mrPoint(rho * std::cos(axis - off), rho * std::sin(axis - off), weight, i);
      MomentAtom pair = p;
      for (int k = 0; k < kMomentCount; ++k) pair.moments[k] = 0.5 * (p.moments[k] + q.moments[k]);
      pair.weight = 2 * weight;
      atoms.push_back(pair);
    }
    const auto expected = mrTotals(atoms.data(), 16);
    const int kept = sim::detail::reduceToSecondMoments(atoms.data(), 16);
    INFO("trial " << trial << ": " << kept << " pairs kept");
    CHECK(kept <= 4);
    const auto got = mrTotals(atoms.data(), kept);
    for (int k = 0; k < kMomentCount; ++k)
      CHECK(got[static_cast<std::size_t>(k)] == Approx(expected[static_cast<std::size_t>(k)]).margin(1e-9));
  }
}

TEST_CASE("a kept set takes the weights of moved moments, and refuses moments outside its cone", "[sim][flat_face]") {
  // The hysteresis of the crescent's reduction (flat_face_patch.cpp): last step's atoms get new weights when
  // they can carry the new moments with positive weights, else the set is reduced afresh.
  MrStream rng{3};
  std::vector<MomentAtom> atoms;
  for (int i = 0; i < 20; ++i) atoms.push_back(mrPoint(2 * rng.next() - 1, 2 * rng.next() - 1, rng.next() + 0.1, i));
  const int kept = sim::detail::reduceToSecondMoments(atoms.data(), 20);
  REQUIRE(kept == kMomentCount);
  // Moments of the same atoms with weights 1 % off: carried again, with those weights.
  double target[kMomentCount] = {};
  std::vector<double> moved;
  for (int a = 0; a < kept; ++a) {
    moved.push_back(atoms[static_cast<std::size_t>(a)].weight * (1 + 0.01 * (a % 3 - 1)));
    for (int k = 0; k < kMomentCount; ++k) target[k] += moved.back() * atoms[static_cast<std::size_t>(a)].moments[k];
  }
  std::vector<MomentAtom> again(atoms.begin(), atoms.begin() + kept);
  REQUIRE(sim::detail::weightsForMoments(again.data(), kept, target));
  for (int a = 0; a < kept; ++a) CHECK(again[static_cast<std::size_t>(a)].weight == Approx(moved[static_cast<std::size_t>(a)]).epsilon(1e-9));
  // One weight negative: refused, the weights untouched.
  for (int k = 0; k < kMomentCount; ++k) target[k] -= 2 * moved[0] * atoms[0].moments[k];
  std::vector<MomentAtom> refused(atoms.begin(), atoms.begin() + kept);
  CHECK_FALSE(sim::detail::weightsForMoments(refused.data(), kept, target));
  for (int a = 0; a < kept; ++a) CHECK(refused[static_cast<std::size_t>(a)].weight == atoms[static_cast<std::size_t>(a)].weight);
  // Moments off the atoms' span (4 atoms cannot carry 6 arbitrary moments): refused.
  double off_span[kMomentCount] = {1, 0.1, -0.2, 0.5, 0.05, 0.3};
  std::vector<MomentAtom> four(atoms.begin(), atoms.begin() + 4);
  CHECK_FALSE(sim::detail::weightsForMoments(four.data(), 4, off_span));
}
