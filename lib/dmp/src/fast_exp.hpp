#pragma once
// exp(x) for x <= 0 without a libm call (the basis activations and the phase are the hot loop of a
// rollout step): x = (32 m + j) ln2/32 + r with |r| <= ln2/64, exp(x) = 2^m * 2^(j/32) * exp(r);
// 2^(j/32) from a 32-entry table, exp(r) from its degree-6 Taylor polynomial (truncation < 2e-18
// relative), 2^m assembled in the exponent bits. Within 2 ulp of std::exp (tested); 0 below -708.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "simd.hpp"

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

/// exp(x[i]) in place for a batch, x <= 700 (values below -708 give exp(-708) ~ 3e-308, i.e. nothing
/// next to a term of order 1; the forcing evaluator's exponents reach at most +600). No table and no branch, so the compiler vectorizes the loop (GCC needs
/// -fno-trapping-math for the clamp; lib/dmp/CMakeLists.txt sets it): x = k ln2 + r, |r| <= ln2/2,
/// exp(r) from its degree-12 Taylor polynomial in Estrin's form (truncation < 2e-16 relative), 2^k
/// assembled in the exponent bits from the rounding constant's low bits. Within 3 ulp of std::exp
/// on [-708, 700] (tested).
inline void fastExpBatch(double* x, int n) {
  constexpr double kInvLn2 = 1.4426950408889634;
  constexpr double kLn2Hi = 6.93147180369123816490e-01, kLn2Lo = 1.90821492927058770002e-10;
  constexpr double kRound = 6755399441055744.0;  // 1.5 * 2^52: its low mantissa bits receive k
  constexpr std::uint64_t kRoundBits = 0x4338000000000000ULL;
  for (int i = 0; i < n; ++i) {
    const double xi = std::max(x[i], -708.0);
    const double shifted = xi * kInvLn2 + kRound;
    std::uint64_t k_bits;
    std::memcpy(&k_bits, &shifted, sizeof k_bits);
    const double kd = shifted - kRound;
    const double r = (xi - kd * kLn2Hi) - kd * kLn2Lo;
    // Estrin's scheme: a dependency chain of depth 4 instead of Horner's 12, so the loop runs at
    // the throughput, not the latency, of the multiplier.
    const double r2 = r * r, r4 = r2 * r2, r8 = r4 * r4;
    const double b0 = 1.0 + r, b1 = 0.5 + r * (1.0 / 6), b2 = 1.0 / 24 + r * (1.0 / 120),
                 b3 = 1.0 / 720 + r * (1.0 / 5040), b4 = 1.0 / 40320 + r * (1.0 / 362880),
                 b5 = 1.0 / 3628800 + r * (1.0 / 39916800), b6 = 1.0 / 479001600;
    const double c0 = b0 + r2 * b1, c1 = b2 + r2 * b3, c2 = b4 + r2 * b5;
    const double p = (c0 + r4 * c1) + r8 * (c2 + r4 * b6);
    const std::uint64_t scale_bits = (k_bits - kRoundBits + 1023) << 52;  // 2^k, k >= -1022
    double scale;
    std::memcpy(&scale, &scale_bits, sizeof scale);
    x[i] = p * scale;
  }
}

/// fastExpBatch compiled with DMP_SIMD_CLONES (fast_exp.cpp), for callers outside a cloned loop.
void expBatch(double* x, int n);

}  // namespace dmp::detail
