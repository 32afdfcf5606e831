// harness::enumFlag: a flag checked against an enum's name table accepts its names and older spellings
// (replaced by the name) and refuses anything else, listing the names.
#include <catch2/catch.hpp>

#include <algorithm>

#include "dmp/variant.hpp"
#include "harness/enum_flag.hpp"

namespace {

std::string parseIntegrator(std::vector<std::string> args) {
  CLI::App app;
  std::string value = "unset";
  app.add_option("--integrator", value)->transform(harness::enumFlag(dmp::kIntegratorNames));
  std::reverse(args.begin(), args.end());  // CLI11 parses a reversed vector
  app.parse(args);
  return value;
}

}  // namespace

TEST_CASE("enum flags accept the names and the older spellings, and refuse the rest") {
  CHECK(parseIntegrator({"--integrator", "rk4"}) == "rk4");
  CHECK(parseIntegrator({"--integrator", "semi_implicit_euler"}) == "semi_implicit_euler");
  CHECK(parseIntegrator({"--integrator", "semi-implicit-euler"}) == "semi_implicit_euler");
  CHECK_THROWS_WITH(parseIntegrator({"--integrator", "leapfrog"}),
                    Catch::Contains("'rk4', 'semi_implicit_euler'") && Catch::Contains("found 'leapfrog'"));
}
