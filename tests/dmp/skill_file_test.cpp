// Skill files round-trip exactly and reject malformed content with the key path.
#include <catch2/catch.hpp>

#include "common/input_error.hpp"
#include "demo_factory.hpp"
#include "dmp/skill_file.hpp"
#include "support/temp_dir.hpp"

namespace {

std::string errorOf(const common::Json& doc) {
  try {
    dmp::skillFromJson(doc, "s.json");
  } catch (const common::InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("skill files round-trip exactly") {
  const dmp::SkillSpec& skill = dmp_test::arcSkill(dmp::Variant::modified);
  test_support::TempDir dir;
  const std::string path = dir.file("skill.json");
  dmp::writeSkillFile(path, skill);
  const dmp::SkillSpec back = dmp::readSkillFile(path);
  CHECK(back.weights == skill.weights);  // bitwise
  CHECK(back.basis.centers == skill.basis.centers);
  CHECK(back.basis.widths == skill.basis.widths);
  CHECK(back.demo_start == skill.demo_start);
  CHECK(back.demo_goal == skill.demo_goal);
  CHECK(back.alpha == skill.alpha);
  CHECK(back.k == skill.k);
  CHECK(back.d == skill.d);
  CHECK(back.tau_s == skill.tau_s);
  CHECK(back.variant == skill.variant);
  CHECK(back.columns == skill.columns);
  CHECK(back.fit.demos.at(0).rmse_m == skill.fit.demos.at(0).rmse_m);
  CHECK(back.fit.solver.final_cost == skill.fit.solver.final_cost);
  CHECK(dmp::skillToJson(back) == dmp::skillToJson(skill));
}

TEST_CASE("skill file errors name the key") {
  const common::Json good = dmp::skillToJson(dmp_test::arcSkill(dmp::Variant::modified));
  CHECK(errorOf(good).empty());
  common::Json doc = good;
  doc["colour"] = "red";
  CHECK_THAT(errorOf(doc), Catch::Contains("s.json") && Catch::Contains("colour") && Catch::Contains("unknown"));
  doc = good;
  doc["weights"][1].erase(3);
  CHECK_THAT(errorOf(doc), Catch::Contains("weights[1]"));
  doc = good;
  doc["variant"] = "fancy";
  CHECK_THAT(errorOf(doc), Catch::Contains("variant"));
  doc = good;
  doc["basis"]["centers"][2] = 5.0;
  CHECK_THAT(errorOf(doc), Catch::Contains("basis"));
  doc = good;
  doc["demo"]["goal"] = {0.0, 1.0};
  CHECK_THAT(errorOf(doc), Catch::Contains("demo.goal"));
  doc = good;
  doc["dimension"] = 2;
  CHECK_THAT(errorOf(doc), Catch::Contains("dimension"));
  doc = good;
  doc["fit"]["solver"]["iterations"] = "many";
  CHECK_THAT(errorOf(doc), Catch::Contains("fit.solver.iterations"));
  doc = good;
  doc.erase("fit");  // a hand-written skill needs no fit report
  CHECK(errorOf(doc).empty());
}
