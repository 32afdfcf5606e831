#pragma once
// Seeded randomness with the same bits on every platform. The standard library fixes its engines'
// output (std::mt19937_64 and friends) but not its distributions: std::uniform_real_distribution and
// std::normal_distribution give different numbers under libstdc++, libc++ and MSVC, and libm's log,
// sin and cos may round differently across C libraries. Everything here is built from 64-bit integer
// arithmetic and the IEEE-754 operations that are exactly rounded (+, −, ×, ÷, sqrt), evaluated in
// double precision without fused multiply-adds, so a seed names the same draws everywhere.
//
// Engine: splitmix64 (Steele, Lea, Flood 2014; the seeding generator of xoshiro): a Weyl sequence
// state += 0x9E3779B97F4A7C15 passed through a 64-bit finalizer. It passes BigCrush, has 8 bytes of
// state and costs a few cycles per word; streams are separated by seeding them through mixSeed.
#include <Eigen/Core>
#include <cstdint>
#include <iterator>
#include <utility>

namespace common {

/// Sub-seed `stream` of `seed`: the (stream+1)-th output of splitmix64 seeded with `seed`, i.e.
/// mixSeed(s, 0) is the first word of Random(s). The one seed-derivation function of the project:
/// give every purpose (scene, sensor, policy, trial i) its own stream so adding one never moves another.
std::uint64_t mixSeed(std::uint64_t seed, std::uint64_t stream);

/// Natural logarithm of a positive finite x from +, −, ×, ÷ and frexp only (argument reduction to
/// [√½, √2) and the atanh series to t^23), so its bits do not depend on the C library. Within 2 ulp of
/// the correctly rounded value; log(1) = 0. Not for x ≤ 0, NaN or infinity (undefined result).
double portableLog(double x);

/// A splitmix64 stream with portable distributions. A UniformRandomBitGenerator, but do not hand it to
/// std::*_distribution or std::shuffle: their algorithms are implementation-defined. Use the members.
class Random {
 public:
  using result_type = std::uint64_t;

  explicit Random(std::uint64_t seed) : state_(seed) {}

  static constexpr result_type min() { return 0; }
  static constexpr result_type max() { return ~result_type{0}; }

  /// The next 64-bit word.
  result_type operator()();

  /// Uniform in [0, 1): the top 53 bits of one word, times 2^−53 (every value a multiple of 2^−53).
  double uniform();
  /// Uniform in [a, b) for finite a < b: a + (b − a)·uniform(), never b (one word).
  double uniform(double a, double b);
  /// Uniform integer in [lo, hi] (inclusive, lo ≤ hi), unbiased by rejection (one word, rarely more).
  std::int64_t uniformInt(std::int64_t lo, std::int64_t hi);
  /// Standard normal, Marsaglia's polar method with portableLog. Draws come in pairs: every second call
  /// returns the cached partner and consumes no word.
  double normal();
  /// Normal with the given mean and standard deviation: mean + stddev·normal().
  double normal(double mean, double stddev);
  /// A point uniform on the unit circle, (x, y)/|(x, y)| for (x, y) uniform in the unit disk (rejection),
  /// so no sin or cos: an angle drawn uniformly in [0, 2π) without its libm rounding.
  Eigen::Vector2d unitCircle();
  /// A point uniform in the disk of radius `radius_m` (rejection from the square).
  Eigen::Vector2d inDisk(double radius_m);

  /// Fisher–Yates shuffle with uniformInt: the same permutation on every standard library.
  template <class RandomIt>
  void shuffle(RandomIt first, RandomIt last) {
    const auto n = static_cast<std::int64_t>(std::distance(first, last));
    for (std::int64_t i = n - 1; i > 0; --i) {
      using std::swap;
      swap(first[i], first[uniformInt(0, i)]);
    }
  }

 private:
  std::uint64_t state_;
  double spare_normal_ = 0.0;
  bool has_spare_normal_ = false;
};

}  // namespace common
