#include "dmp/variant.hpp"

#include <stdexcept>

namespace dmp {

const char* toString(Variant variant) {
  switch (variant) {
    case Variant::classic: return "classic";
    case Variant::rotation: return "rotation";
    case Variant::modified: return "modified";
  }
  return "?";
}

Variant parseVariant(const std::string& name) {
  if (name == "classic") return Variant::classic;
  if (name == "rotation") return Variant::rotation;
  if (name == "modified") return Variant::modified;
  throw std::invalid_argument("unknown variant '" + name + "' (expected classic, rotation or modified)");
}

const char* toString(Integrator integrator) {
  switch (integrator) {
    case Integrator::rk4: return "rk4";
    case Integrator::semi_implicit_euler: return "semi-implicit-euler";
  }
  return "?";
}

Integrator parseIntegrator(const std::string& name) {
  if (name == "rk4") return Integrator::rk4;
  if (name == "semi-implicit-euler" || name == "euler") return Integrator::semi_implicit_euler;
  throw std::invalid_argument("unknown integrator '" + name + "' (expected rk4 or semi-implicit-euler)");
}

}  // namespace dmp
