#include "integration.hpp"

#include "simd.hpp"

namespace dmp::detail {

DMP_SIMD_CLONES void rk4Steps(double* x, double* v, const double* g, const double* F1, const double* F2,
                              const double* F4, double k, double d, double h, int n) {
  for (int i = 0; i < n; i += kLanes) {
    Lanes xi = loadLanes(x + i), vi = loadLanes(v + i);
    rk4Step(xi, vi, loadLanes(g + i), loadLanes(F1 + i), loadLanes(F2 + i), loadLanes(F4 + i), k, d, h);
    storeLanes(x + i, xi);
    storeLanes(v + i, vi);
  }
}

DMP_SIMD_CLONES void semiImplicitEulerSteps(double* x, double* v, const double* g, const double* F1, double k,
                                            double d, double h, int n) {
  for (int i = 0; i < n; i += kLanes) {
    Lanes xi = loadLanes(x + i), vi = loadLanes(v + i);
    semiImplicitEulerStep(xi, vi, loadLanes(g + i), loadLanes(F1 + i), k, d, h);
    storeLanes(x + i, xi);
    storeLanes(v + i, vi);
  }
}

}  // namespace dmp::detail
