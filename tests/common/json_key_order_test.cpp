// common::keysInFileOrder / arrangeInOrder: the order a file writes an object's keys, which
// common::Json (sorted keys) forgets.
#include "common/json_key_order.hpp"

#include <algorithm>
#include <catch2/catch.hpp>

#include "common/input_error.hpp"
#include "common/random.hpp"
#include "support/temp_dir.hpp"

using Catch::Matchers::Contains;

TEST_CASE("keysInFileOrder returns the keys of the pointed object in the file's order") {
  test_support::TempDir dir;
  std::vector<std::string> keys{"a", "b.c", "zeta", "m", "a1", "Z", "world.contact.model", "policy.type"};
  common::Random rng(11);
  for (int trial = 0; trial < 20; ++trial) {
    rng.shuffle(keys.begin(), keys.end());
    std::string body;
    for (const auto& k : keys) body += (body.empty() ? "" : ", ") + ("\"" + k + "\": [1, {\"y\": 0, \"x\": 1}]");
    const auto path = dir.write("doc.json", "{\"kind\": \"x\", \"outer\": {\"sweep\": {" + body + "}}}");
    CHECK(common::keysInFileOrder(path, "/outer/sweep") == keys);
  }
}

TEST_CASE("keysInFileOrder of a missing or non-object place is empty") {
  test_support::TempDir dir;
  const auto path = dir.write("doc.json", R"({"b": 1, "a": [1, 2], "c": {}})");
  CHECK(common::keysInFileOrder(path, "/nothing").empty());
  CHECK(common::keysInFileOrder(path, "/a").empty());
  CHECK(common::keysInFileOrder(path, "/c").empty());
  CHECK(common::keysInFileOrder(path, "") == std::vector<std::string>{"b", "a", "c"});
}

TEST_CASE("keysInFileOrder reports a syntax error with file line and column") {
  test_support::TempDir dir;
  const auto path = dir.write("bad.json", "{\n  \"sweep\": {\"a\": [1,]\n}");
  try {
    common::keysInFileOrder(path, "/sweep");
    FAIL("expected an InputError");
  } catch (const common::InputError& e) {
    CHECK_THAT(e.what(), Contains(path + ":2:"));
  }
  CHECK_THROWS_AS(common::keysInFileOrder(dir.path().string() + "/missing.json", ""), common::InputError);
}

TEST_CASE("arrangeInOrder is a permutation of its keys led by the file order") {
  const std::vector<std::string> keys{"a", "b", "c", "d"};
  CHECK(common::arrangeInOrder(keys, {"c", "a"}) == std::vector<std::string>{"c", "a", "b", "d"});
  CHECK(common::arrangeInOrder(keys, {}) == keys);
  // Keys the file has but the document lost are dropped; duplicates in the order count once.
  CHECK(common::arrangeInOrder(keys, {"x", "d", "d", "b"}) == std::vector<std::string>{"d", "b", "a", "c"});
  common::Random rng(5);
  std::vector<std::string> order = keys;
  for (int trial = 0; trial < 10; ++trial) {
    rng.shuffle(order.begin(), order.end());
    CHECK(common::arrangeInOrder(keys, order) == order);
  }
}
