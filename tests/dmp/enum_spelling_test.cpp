// The DMP enums' names: snake_case, each read back as itself; the older spellings that committed skill
// files and scripts used still read, and are written in the new spelling.
#include <catch2/catch.hpp>

#include <cctype>

#include "demo_factory.hpp"
#include "dmp/fit.hpp"
#include "dmp/skill_file.hpp"

namespace {

bool snakeCase(const std::string& s) {
  if (s.empty() || s.front() == '_' || s.back() == '_') return false;
  for (char c : s)
    if (!(std::islower(static_cast<unsigned char>(c)) || std::isdigit(static_cast<unsigned char>(c)) || c == '_'))
      return false;
  return true;
}

template <class E, std::size_t N>
void checkTable(const common::EnumNames<E, N>& names) {
  for (const auto& n : names) {
    const std::string name = common::enumName(names, n.value);
    INFO(n.name << " -> " << name);
    CHECK(snakeCase(name));
    CHECK(common::parseEnum(names, name) == n.value);
    CHECK(common::parseEnum(names, n.name) == n.value);
  }
}

}  // namespace

TEST_CASE("DMP enum names are snake_case and read back") {
  checkTable(dmp::kVariantNames);
  checkTable(dmp::kIntegratorNames);
  checkTable(dmp::kFitMethodNames);
  CHECK(dmp::parseIntegrator("semi-implicit-euler") == dmp::Integrator::semi_implicit_euler);
  CHECK(std::string(dmp::toString(dmp::Integrator::semi_implicit_euler)) == "semi_implicit_euler");
  CHECK(dmp::parseFitMethod("ceres-trajectory") == dmp::FitMethod::ceres_trajectory);
  CHECK_THROWS_AS(dmp::parseFitMethod("ceres trajectory"), std::invalid_argument);
}

TEST_CASE("A skill file with the older fit method spelling loads and is written with the new one") {
  common::Json doc = dmp::skillToJson(dmp_test::arcSkill(dmp::Variant::modified));
  doc["fit"]["method"] = "ceres-trajectory";
  const dmp::SkillSpec skill = dmp::skillFromJson(doc, "old.json");
  CHECK(skill.fit.method == "ceres_trajectory");
  CHECK(dmp::skillToJson(skill)["fit"]["method"] == "ceres_trajectory");
  doc["fit"]["method"] = "ceres-trajectories";
  CHECK_THROWS_WITH(dmp::skillFromJson(doc, "old.json"),
                    Catch::Contains("old.json") && Catch::Contains("method") && Catch::Contains("'ceres_trajectory'"));
}
