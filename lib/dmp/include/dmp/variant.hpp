#pragma once
// The three DMP variants of the paper, differing only in how the learned forcing term is mapped onto a
// new start and goal (the transformation system itself is the same).
#include <string>

#include "common/enum_names.hpp"

namespace dmp {

enum class Variant {
  classic,   ///< Ijspeert: per-dimension (g - x0) scaling (eq. 4)
  rotation,  ///< Koutras & Doulgeri, Si et al.: s_g R_g f (eq. 6-9)
  modified,  ///< the paper's: s_g L(b,c) R_g f (eq. 13)
};

inline constexpr common::EnumNames<Variant, 3> kVariantNames{
    {{Variant::classic, "classic"}, {Variant::rotation, "rotation"}, {Variant::modified, "modified"}}};

const char* toString(Variant variant);
/// Throws std::invalid_argument for an unknown name (callers turn it into an InputError with a location).
Variant parseVariant(const std::string& name);

enum class Integrator {
  rk4,                  ///< classical Runge-Kutta, 4th order
  semi_implicit_euler,  ///< symplectic Euler: velocity first, then position with the new velocity
};

/// "semi-implicit-euler" and "euler" are older spellings, still read.
inline constexpr common::EnumNames<Integrator, 4> kIntegratorNames{{{Integrator::rk4, "rk4"},
                                                                   {Integrator::semi_implicit_euler, "semi_implicit_euler"},
                                                                   {Integrator::semi_implicit_euler, "semi-implicit-euler"},
                                                                   {Integrator::semi_implicit_euler, "euler"}}};

const char* toString(Integrator integrator);
Integrator parseIntegrator(const std::string& name);

}  // namespace dmp
