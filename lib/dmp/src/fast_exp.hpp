#pragma once
// exp(x) for x <= 0 without a libm call (the basis activations and the phase are the hot loop of a
// rollout step): x = (32 m + j) ln2/32 + r with |r| <= ln2/64, exp(x) = 2^m * 2^(j/32) * exp(r);
// 2^(j/32) from a 32-entry table, exp(r) from its degree-6 Taylor polynomial (truncation < 2e-18
// relative), 2^m assembled in the exponent bits. Within 2 ulp of std::exp (tested); 0 below -708.
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace dmp::detail {

inline std::array<double, 32> makeTwoToTheJOver32() {
  std::array<double, 32> t{};
  for (int j = 0; j < 32; ++j) t[j] = std::exp2(j / 32.0);
  return t;
}
// Initialized before main (no guard on the hot path); a constant, not state.
inline const std::array<double, 32> kTwoToTheJOver32 = makeTwoToTheJOver32();

inline double fastExpNonPositive(double x) {
  constexpr double kScale = 46.166241308446828;  // 32 / ln2
  constexpr double kLn2Hi = 6.93147180369123816490e-01 / 32, kLn2Lo = 1.90821492927058770002e-10 / 32;
  constexpr double kRound = 6755399441055744.0;  // 1.5 * 2^52: adding it rounds to the nearest integer
  if (x < -708.0) return 0.0;
  const double kd = (x * kScale + kRound) - kRound;
  const auto k = static_cast<std::int64_t>(kd);
  const double r = (x - kd * kLn2Hi) - kd * kLn2Lo;
  const double r2 = r * r;
  // exp(r) - 1 = r + r^2/2 + ... + r^6/720, grouped for instruction-level parallelism; adding the 1
  // last (t + t q) keeps the rounding error near half an ulp.
  const double q = r + r2 * ((0.5 + r * (1.0 / 6)) + r2 * ((1.0 / 24 + r * (1.0 / 120)) + r2 * (1.0 / 720)));
  const std::int64_t m = k >> 5;  // floor(k / 32) for negative k too (arithmetic shift)
  const auto bits = static_cast<std::uint64_t>(m + 1023) << 52;
  double scale;
  std::memcpy(&scale, &bits, sizeof scale);
  const double t = kTwoToTheJOver32[static_cast<std::size_t>(k & 31)];
  return (t + t * q) * scale;
}

}  // namespace dmp::detail
