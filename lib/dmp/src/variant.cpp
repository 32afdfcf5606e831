#include "dmp/variant.hpp"

namespace dmp {

const char* toString(Variant variant) { return common::enumName(kVariantNames, variant); }
Variant parseVariant(const std::string& name) { return common::parseEnumOrThrow(kVariantNames, name, "variant"); }

const char* toString(Integrator integrator) { return common::enumName(kIntegratorNames, integrator); }
Integrator parseIntegrator(const std::string& name) {
  return common::parseEnumOrThrow(kIntegratorNames, name, "integrator");
}

}  // namespace dmp
