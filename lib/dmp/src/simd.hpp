#pragma once
// The two tools of the rollout's hot loops: function clones per instruction set, and a 4-double value.
#include <cstdint>
#include <cstring>

// Hot loops marked with this are compiled three times on x86-64 ELF builds (AVX-512, AVX2, baseline)
// and the loader picks one for the CPU. None of the clones fuses a multiply and an add
// (-ffp-contract=off, lib/dmp/CMakeLists.txt), so all round every operation alike and results are
// bit-identical on every x86-64 CPU.
#if defined(__x86_64__) && defined(__ELF__) && (defined(__clang__) ? __clang_major__ >= 14 : defined(__GNUC__))
#define DMP_SIMD_CLONES __attribute__((target_clones("avx512f", "avx2", "default")))
#else
#define DMP_SIMD_CLONES
#endif

namespace dmp::detail {

/// Four doubles as one value (GCC/Clang vector extension): one AVX register, two SSE2 registers.
/// Arithmetic on it is element-wise and rounds exactly like the same scalar code.
using Lanes = double __attribute__((vector_size(4 * sizeof(double))));
inline constexpr int kLanes = 4;

// Always inlined, so they take the register width of the clone they are inlined into and never pass
// a Lanes across a call (the ABI note GCC gives for that, -Wpsabi, is turned off for lib/dmp).
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpsabi"
inline __attribute__((always_inline)) Lanes loadLanes(const double* p) {
  Lanes v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
inline __attribute__((always_inline)) void storeLanes(double* p, const Lanes& v) { std::memcpy(p, &v, sizeof v); }
#pragma GCC diagnostic pop

}  // namespace dmp::detail
