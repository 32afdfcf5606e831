#include "integration.hpp"

#include "simd.hpp"

namespace dmp::detail {
namespace {

// The loops' bodies, inlined into each clone. Written directly in a target_clones function, clang 14 rejects
// every loadLanes() call of the baseline clone ("AVX vector return ... without 'avx' enabled changes the
// ABI") although no call remains after inlining; it does not check calls made in an inlined template.
template <int = 0>
inline __attribute__((always_inline)) void rk4Lanes(double* x, double* v, const double* g, const double* F1,
                                                    const double* F2, const double* F4, double k, double d,
                                                    double h, int n) {
  for (int i = 0; i < n; i += kLanes) {
    Lanes xi = loadLanes(x + i), vi = loadLanes(v + i);
    rk4Step(xi, vi, loadLanes(g + i), loadLanes(F1 + i), loadLanes(F2 + i), loadLanes(F4 + i), k, d, h);
    storeLanes(x + i, xi);
    storeLanes(v + i, vi);
  }
}

template <int = 0>
inline __attribute__((always_inline)) void semiImplicitEulerLanes(double* x, double* v, const double* g,
                                                                  const double* F1, double k, double d, double h,
                                                                  int n) {
  for (int i = 0; i < n; i += kLanes) {
    Lanes xi = loadLanes(x + i), vi = loadLanes(v + i);
    semiImplicitEulerStep(xi, vi, loadLanes(g + i), loadLanes(F1 + i), k, d, h);
    storeLanes(x + i, xi);
    storeLanes(v + i, vi);
  }
}

}  // namespace

DMP_SIMD_CLONES void rk4Steps(double* x, double* v, const double* g, const double* F1, const double* F2,
                              const double* F4, double k, double d, double h, int n) {
  rk4Lanes(x, v, g, F1, F2, F4, k, d, h, n);
}

DMP_SIMD_CLONES void semiImplicitEulerSteps(double* x, double* v, const double* g, const double* F1, double k,
                                            double d, double h, int n) {
  semiImplicitEulerLanes(x, v, g, F1, k, d, h, n);
}

}  // namespace dmp::detail
