// common::EnumNames: one table per enum gives the written name, the accepted older spellings, the
// choices in messages and the reader's errors.
#include <catch2/catch.hpp>

#include <cctype>

#include "common/enum_names.hpp"
#include "common/input_error.hpp"
#include "common/json_file.hpp"

namespace {

enum class Shape { disk, square_plate };
constexpr common::EnumNames<Shape, 3> kShapeNames{
    {{Shape::disk, "disk"}, {Shape::square_plate, "square_plate"}, {Shape::square_plate, "square-plate"}}};

}  // namespace

TEST_CASE("An enum table writes the first spelling and reads every spelling") {
  CHECK(std::string(common::enumName(kShapeNames, Shape::square_plate)) == "square_plate");
  CHECK(common::parseEnum(kShapeNames, "square-plate") == Shape::square_plate);
  CHECK(common::parseEnum(kShapeNames, "square_plate") == Shape::square_plate);
  CHECK(common::parseEnum(kShapeNames, "disk") == Shape::disk);
  CHECK_FALSE(common::parseEnum(kShapeNames, "Disk").has_value());
  CHECK(common::enumChoices(kShapeNames) == "'disk', 'square_plate'");  // older spellings are not offered
  CHECK_THROWS_WITH(common::parseEnumOrThrow(kShapeNames, "cone", "shape"),
                    "unknown shape 'cone' (expected one of 'disk', 'square_plate')");
}

TEST_CASE("readEnum names the file, the key, what was found and the choices") {
  const common::Json doc = common::Json::parse(R"({"shape": "square-plate", "bad": "cone", "n": 3})");
  const common::JsonReader r(doc, "f.json");
  CHECK(common::readEnum(r, "shape", kShapeNames) == Shape::square_plate);
  CHECK(common::readEnum(r, "missing", kShapeNames, Shape::disk) == Shape::disk);
  CHECK_THROWS_WITH(common::readEnum(r, "bad", kShapeNames),
                    Catch::Contains("f.json") && Catch::Contains("bad") && Catch::Contains("'disk', 'square_plate'") &&
                        Catch::Contains("found 'cone'"));
  CHECK_THROWS_AS(common::readEnum(r, "n", kShapeNames), common::InputError);
}
