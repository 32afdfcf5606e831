#include "common/json_file.hpp"

#include <catch2/catch.hpp>

#include "common/atomic_file.hpp"
#include "support/temp_dir.hpp"

using common::InputError;
using common::JsonReader;
using Catch::Matchers::Contains;

namespace {

// The message of the InputError that `fn` throws; fails the test if it throws nothing.
template <class Fn>
std::string errorOf(Fn&& fn) {
  try {
    fn();
  } catch (const InputError& e) {
    return e.what();
  }
  FAIL("expected an InputError");
  return {};
}

}  // namespace

TEST_CASE("a missing file is named in the error") {
  const std::string msg = errorOf([] { common::readJsonFile("/nonexistent/world.json"); });
  CHECK_THAT(msg, Contains("/nonexistent/world.json") && Contains("not found"));
}

TEST_CASE("a directory instead of a file is rejected") {
  test_support::TempDir dir;
  const std::string msg = errorOf([&] { common::readJsonFile(dir.path().string()); });
  CHECK_THAT(msg, Contains("is a directory"));
}

TEST_CASE("an empty or blank file is rejected") {
  test_support::TempDir dir;
  for (const char* text : {"", "  \n\t\n"}) {
    const auto path = dir.write("empty.json", text);
    CHECK_THAT(errorOf([&] { common::readJsonFile(path); }), Contains(path) && Contains("empty"));
  }
}

TEST_CASE("a binary file is rejected") {
  test_support::TempDir dir;
  const auto path = dir.write("blob.json", std::string("{\"a\":\0\x01\x02}", 9));
  CHECK_THAT(errorOf([&] { common::readJsonFile(path); }), Contains("binary"));
}

TEST_CASE("syntax errors report the line and column of the fault") {
  test_support::TempDir dir;
  SECTION("truncated document") {
    const auto path = dir.write("cut.json", "{\n  \"a\": 1,\n  \"b\": [1, 2");
    const auto msg = errorOf([&] { common::readJsonFile(path); });
    CHECK_THAT(msg, Contains(path + ":3:"));
  }
  SECTION("stray character") {
    const auto path = dir.write("bad.json", "{\n  \"a\": 1,\n  \"b\": x\n}");
    const auto msg = errorOf([&] { common::readJsonFile(path); });
    CHECK_THAT(msg, Contains(path + ":3:8"));
  }
  SECTION("NaN is not JSON") {
    const auto path = dir.write("nan.json", "{\"a\": NaN}");
    CHECK_THAT(errorOf([&] { common::readJsonFile(path); }), Contains(path + ":1:"));
  }
}

TEST_CASE("type errors and range errors and unknown keys name the key path") {
  const common::Json doc = common::Json::parse(R"({"ring": {"inner_diameter_m": "wide", "height_m": -1,
      "extra": 3, "n": 2.5}, "list": [1, "two"]})");
  JsonReader root(doc, "world.json");
  const JsonReader ring = root.object("ring");
  CHECK_THAT(errorOf([&] { ring.number("inner_diameter_m"); }),
             Contains("world.json: key 'ring.inner_diameter_m'") && Contains("expected a number") &&
                 Contains("string"));
  CHECK_THAT(errorOf([&] { ring.positive("height_m"); }), Contains("ring.height_m") && Contains("> 0"));
  CHECK_THAT(errorOf([&] { ring.integer("n"); }), Contains("ring.n") && Contains("integer"));
  CHECK_THAT(errorOf([&] { ring.number("missing_m"); }), Contains("ring.missing_m") && Contains("missing"));
  CHECK_THAT(errorOf([&] { root.numbers("list"); }), Contains("list[1]"));
  CHECK_THAT(errorOf([&] { ring.finish(); }), Contains("ring.extra") && Contains("unknown key"));
}

TEST_CASE("getters return values and defaults and finish accepts a fully read object") {
  const common::Json doc = common::Json::parse(R"({"a": 1.5, "b": 3, "c": true, "d": "x", "v": [1, 2, 3]})");
  JsonReader r(doc, "f.json");
  CHECK(r.number("a") == 1.5);
  CHECK(r.integer("b") == 3);
  CHECK(r.number("b") == 3.0);  // an integer is a number
  CHECK(r.boolean("c"));
  CHECK(r.oneOf("d", {"x", "y"}) == "x");
  CHECK(r.vector("v", 3) == Eigen::Vector3d(1, 2, 3));
  CHECK(r.number("absent", 7.0) == 7.0);
  CHECK_NOTHROW(r.finish());
  CHECK_THROWS_AS(r.vector("v", 2), InputError);
  CHECK_THROWS_AS(r.oneOf("d", {"y", "z"}), InputError);
}

TEST_CASE("set overrides follow key paths and reject impossible ones") {
  common::Json doc = common::Json::parse(R"({"world": {"contact": {"model": "rigid"}}, "seeds": [1, 2]})");
  common::applyOverride(doc, "world.contact.model=hunt_crossley");
  CHECK(doc["world"]["contact"]["model"] == "hunt_crossley");
  common::applyOverride(doc, "world.contact.stiffness=4e5");
  CHECK(doc["world"]["contact"]["stiffness"].get<double>() == 4e5);
  common::applyOverride(doc, "seeds.1=9");
  CHECK(doc["seeds"][1] == 9);
  CHECK_THROWS_AS(common::applyOverride(doc, "world.nothing.model=x"), InputError);
  CHECK_THROWS_AS(common::applyOverride(doc, "seeds.5=1"), InputError);
  CHECK_THROWS_AS(common::applyOverride(doc, "noequals"), InputError);
  CHECK_THROWS_AS(common::applyOverride(doc, "world..x=1"), InputError);
}

TEST_CASE("atomic writes replace the whole file and leave no temporary behind") {
  test_support::TempDir dir;
  const auto path = dir.write("out.json", "old content");
  common::writeFileAtomic(path, "new");
  CHECK(test_support::readAll(path) == "new");
  int entries = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir.path())) ++entries;
  CHECK(entries == 1);
  CHECK_THROWS(common::writeFileAtomic(dir.file("no/such/dir/out.json"), "x"));
}

TEST_CASE("paths inside a file resolve against that file's folder, absolute paths stay") {
  CHECK(common::resolveRelativeTo("experiments/peg_ring.json", "../worlds/peg_ring.json") == "worlds/peg_ring.json");
  CHECK(common::resolveRelativeTo("experiments/peg_ring.json", "skills/./insert.json") ==
        "experiments/skills/insert.json");
  CHECK(common::resolveRelativeTo("/data/run/exp.json", "tree.xml") == "/data/run/tree.xml");
  CHECK(common::resolveRelativeTo("experiments/peg_ring.json", "/abs/world.json") == "/abs/world.json");
  CHECK(common::resolveRelativeTo("experiments/peg_ring.json", "/abs/x/../world.json") == "/abs/world.json");
  // A file in the current directory: its siblings are plain relative paths.
  CHECK(common::resolveRelativeTo("exp.json", "world.json") == "world.json");
}

TEST_CASE("the JSON library's shape errors are described in our words, never its own") {
  using common::Json;
  const auto describe = [](auto&& provoke) -> std::string {
    try {
      provoke();
    } catch (const Json::exception& e) {
      return common::describeJsonShapeError(e);
    }
    return "no exception";
  };
  const Json number = 3, object = Json::object(), list = Json::array({1});
  const std::pair<std::string, std::string> cases[] = {
      {describe([&] { (void)number.at("groups"); }), "a number where an object or a list was expected"},
      {describe([&] { (void)object.at("groups"); }), "key 'groups' missing"},
      {describe([&] { (void)list.at(5); }), "a list too short (no element 5)"},
      {describe([&] { (void)Json("text").get<double>(); }), "a string where a number was expected"},
  };
  for (const auto& [got, expected] : cases) {
    CHECK(got == expected);
    CHECK(got.find("json.exception") == std::string::npos);
  }
}
