// readTextFile reads gzip files decompressed (committed result logs are kept as .jsonl.gz).
#include <zlib.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <string>

#include "common/input_error.hpp"
#include "common/json_file.hpp"
#include "support/temp_dir.hpp"

namespace fs = std::filesystem;

namespace {

// One gzip member holding `text` (what `gzip -c` writes).
std::string gzipped(const std::string& text) {
  z_stream z{};
  REQUIRE(deflateInit2(&z, 9, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY) == Z_OK);
  std::string out(deflateBound(&z, static_cast<uLong>(text.size())) + 32, '\0');
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(text.data()));
  z.avail_in = static_cast<uInt>(text.size());
  z.next_out = reinterpret_cast<Bytef*>(out.data());
  z.avail_out = static_cast<uInt>(out.size());
  REQUIRE(deflate(&z, Z_FINISH) == Z_STREAM_END);
  out.resize(z.total_out);
  deflateEnd(&z);
  return out;
}

void writeBytes(const fs::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

}  // namespace

TEST_CASE("readTextFile: a .gz file reads as its text, and a missing file falls back to its .gz", "[common][gzip]") {
  test_support::TempDir dir;
  // Long enough to span several of the decoder's output chunks.
  std::string text;
  for (int i = 0; i < 20000; ++i) text += "{\"record\":\"trial\",\"insertion\":" + std::to_string(i) + "}\n";
  writeBytes(dir.path() / "log.jsonl.gz", gzipped(text));
  CHECK(common::readTextFile((dir.path() / "log.jsonl.gz").string()) == text);
  CHECK(common::readTextFile((dir.path() / "log.jsonl").string()) == text);
  CHECK(common::textFileExists((dir.path() / "log.jsonl").string()));
  CHECK_FALSE(common::textFileExists((dir.path() / "other.jsonl").string()));
  // The plain file wins when both exist (a run being written next to an old compressed copy).
  writeBytes(dir.path() / "log.jsonl", "plain\n");
  CHECK(common::readTextFile((dir.path() / "log.jsonl").string()) == "plain\n");
}

TEST_CASE("readTextFile: concatenated gzip members read as one text, as zcat reads them", "[common][gzip]") {
  test_support::TempDir dir;
  writeBytes(dir.path() / "two.jsonl.gz", gzipped("first\n") + gzipped("second\n"));
  CHECK(common::readTextFile((dir.path() / "two.jsonl.gz").string()) == "first\nsecond\n");
}

TEST_CASE("readTextFile: a truncated or corrupt .gz, or one holding binary, is a one-line error naming it", "[common][gzip]") {
  test_support::TempDir dir;
  const std::string whole = gzipped(std::string(5000, 'x') + "\n");
  const fs::path cut = dir.path() / "cut.jsonl.gz";
  writeBytes(cut, whole.substr(0, whole.size() / 2));
  CHECK_THROWS_WITH(common::readTextFile(cut.string()), Catch::Contains(cut.string()) && Catch::Contains("not a complete gzip file"));
  const fs::path junk = dir.path() / "junk.jsonl.gz";
  writeBytes(junk, "this is not gzip at all");
  CHECK_THROWS_AS(common::readTextFile(junk.string()), common::InputError);
  const fs::path binary = dir.path() / "binary.jsonl.gz";
  writeBytes(binary, gzipped(std::string("a\0b", 3)));
  CHECK_THROWS_WITH(common::readTextFile(binary.string()), Catch::Contains("NUL bytes"));
}
