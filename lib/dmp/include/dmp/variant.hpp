#pragma once
// The three DMP variants of the paper, differing only in how the learned forcing term is mapped onto a
// new start and goal (the transformation system itself is the same).
#include <string>

namespace dmp {

enum class Variant {
  classic,   ///< Ijspeert: per-dimension (g - x0) scaling (eq. 4)
  rotation,  ///< Koutras & Doulgeri, Si et al.: s_g R_g f (eq. 6-9)
  modified,  ///< the paper's: s_g L(b,c) R_g f (eq. 13)
};

const char* toString(Variant variant);
/// Throws std::invalid_argument for an unknown name (callers turn it into an InputError with a location).
Variant parseVariant(const std::string& name);

enum class Integrator {
  rk4,                  ///< classical Runge-Kutta, 4th order
  semi_implicit_euler,  ///< symplectic Euler: velocity first, then position with the new velocity
};

const char* toString(Integrator integrator);
Integrator parseIntegrator(const std::string& name);

}  // namespace dmp
