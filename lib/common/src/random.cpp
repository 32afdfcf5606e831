#include "common/random.hpp"

#include <cmath>

// This file is compiled with -ffp-contract=off (lib/common/CMakeLists.txt): a fused multiply-add rounds
// once where the source rounds twice, which would change the bits on targets that have FMA.

namespace common {
namespace {

constexpr std::uint64_t kGolden = 0x9E3779B97F4A7C15ULL;

std::uint64_t finalize(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

}  // namespace

std::uint64_t mixSeed(std::uint64_t seed, std::uint64_t stream) { return finalize(seed + kGolden * (stream + 1)); }

double portableLog(double x) {
  int e = 0;
  double m = std::frexp(x, &e);  // exact: x = m·2^e, m in [0.5, 1)
  if (m < 0.70710678118654752440) {
    m *= 2.0;
    --e;
  }
  // log m = 2 atanh t with t = (m − 1)/(m + 1), |t| ≤ 0.1716; the series Σ t^(2k+1)/(2k+1) to k = 11
  // leaves a remainder below 2^−60 relative.
  const double t = (m - 1.0) / (m + 1.0);
  const double t2 = t * t;
  double p = 1.0 / 23.0;
  p = p * t2 + 1.0 / 21.0;
  p = p * t2 + 1.0 / 19.0;
  p = p * t2 + 1.0 / 17.0;
  p = p * t2 + 1.0 / 15.0;
  p = p * t2 + 1.0 / 13.0;
  p = p * t2 + 1.0 / 11.0;
  p = p * t2 + 1.0 / 9.0;
  p = p * t2 + 1.0 / 7.0;
  p = p * t2 + 1.0 / 5.0;
  p = p * t2 + 1.0 / 3.0;
  const double log_m = 2.0 * t + 2.0 * t * (t2 * p);
  // ln 2 split so that e·ln2_hi is exact for |e| < 2^11 (the fdlibm constants).
  constexpr double kLn2Hi = 6.93147180369123816490e-01, kLn2Lo = 1.90821492927058770002e-10;
  const double k = static_cast<double>(e);
  return k * kLn2Hi + (k * kLn2Lo + log_m);
}

Random::result_type Random::operator()() {
  state_ += kGolden;
  return finalize(state_);
}

double Random::uniform() { return static_cast<double>((*this)() >> 11) * 0x1.0p-53; }

double Random::uniform(double a, double b) {
  const double x = a + (b - a) * uniform();
  return x < b ? x : std::nextafter(b, a);  // (b − a)·u may round up to b − a
}

std::int64_t Random::uniformInt(std::int64_t lo, std::int64_t hi) {
  const std::uint64_t span = static_cast<std::uint64_t>(hi) - static_cast<std::uint64_t>(lo) + 1;  // 0: all 2^64
  std::uint64_t w = (*this)();
  if (span != 0) {
    // Reject the lowest 2^64 mod span words, so that w mod span is uniform.
    const std::uint64_t threshold = (0 - span) % span;
    while (w < threshold) w = (*this)();
    w %= span;
  }
  return static_cast<std::int64_t>(static_cast<std::uint64_t>(lo) + w);
}

double Random::normal() {
  if (has_spare_normal_) {
    has_spare_normal_ = false;
    return spare_normal_;
  }
  double u = 0, v = 0, s = 0;
  do {
    u = static_cast<double>((*this)() >> 11) * 0x1.0p-52 - 1.0;  // [-1, 1), exact
    v = static_cast<double>((*this)() >> 11) * 0x1.0p-52 - 1.0;
    s = u * u + v * v;
  } while (s >= 1.0 || s == 0.0);
  const double f = std::sqrt(-2.0 * portableLog(s) / s);
  spare_normal_ = v * f;
  has_spare_normal_ = true;
  return u * f;
}

double Random::normal(double mean, double stddev) { return mean + stddev * normal(); }

Eigen::Vector2d Random::unitCircle() {
  double u = 0, v = 0, s = 0;
  do {
    u = static_cast<double>((*this)() >> 11) * 0x1.0p-52 - 1.0;
    v = static_cast<double>((*this)() >> 11) * 0x1.0p-52 - 1.0;
    s = u * u + v * v;
  } while (s >= 1.0 || s < 0x1.0p-40);  // away from 0, where the direction is dominated by the grid
  const double r = std::sqrt(s);
  return {u / r, v / r};
}

Eigen::Vector2d Random::inDisk(double radius_m) {
  double u = 0, v = 0;
  do {
    u = static_cast<double>((*this)() >> 11) * 0x1.0p-52 - 1.0;
    v = static_cast<double>((*this)() >> 11) * 0x1.0p-52 - 1.0;
  } while (u * u + v * v >= 1.0);
  return {radius_m * u, radius_m * v};
}

}  // namespace common
