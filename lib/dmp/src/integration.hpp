#pragma once
// One integration step of one dimension of the DMP transformation system in normalized time
// (h = dt / tau): dx = v h, dv = (k (g - x) - d v + F) h. The dimensions are decoupled once the forcing
// F is known, and F depends on time only, so a step needs F at the start, middle and end.
// Templated so the Ceres trajectory fit differentiates through exactly the integrator rollouts use
// (T = ceres::Jet, G = double), and rollouts step four dimensions at once (T = G = Lanes).
namespace dmp::detail {

template <typename T, typename G>
inline T acceleration(const T& x, const T& v, const G& g, const T& F, double k, double d) {
  return k * (g - x) - d * v + F;
}

/// Classical RK4 with F1 = F(t), F2 = F(t + h/2), F4 = F(t + h).
template <typename T, typename G>
inline void rk4Step(T& x, T& v, const G& g, const T& F1, const T& F2, const T& F4, double k, double d,
                    double h) {
  const T k1x = v;
  const T k1v = acceleration(x, v, g, F1, k, d);
  const T x2 = x + (0.5 * h) * k1x, v2 = v + (0.5 * h) * k1v;
  const T k2v = acceleration(x2, v2, g, F2, k, d);
  const T x3 = x + (0.5 * h) * v2, v3 = v + (0.5 * h) * k2v;
  const T k3v = acceleration(x3, v3, g, F2, k, d);
  const T x4 = x + h * v3, v4 = v + h * k3v;
  const T k4v = acceleration(x4, v4, g, F4, k, d);
  x = x + (h / 6.0) * (k1x + 2.0 * v2 + 2.0 * v3 + v4);
  v = v + (h / 6.0) * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
}

/// Semi-implicit (symplectic) Euler: the new velocity moves the position.
template <typename T, typename G>
inline void semiImplicitEulerStep(T& x, T& v, const G& g, const T& F1, double k, double d, double h) {
  v = v + h * acceleration(x, v, g, F1, k, d);
  x = x + h * v;
}

/// The steps above for n dimensions (a multiple of kLanes; arrays padded to it), four at a time.
/// Cloned per instruction set (simd.hpp); the same bits as the scalar steps.
void rk4Steps(double* x, double* v, const double* g, const double* F1, const double* F2, const double* F4,
              double k, double d, double h, int n);
void semiImplicitEulerSteps(double* x, double* v, const double* g, const double* F1, double k, double d, double h,
                            int n);

}  // namespace dmp::detail
