#pragma once
// Reading JSON input files with errors a user can act on: syntax errors carry file:line:column,
// semantic errors (wrong type, out of range, unknown key) carry the key path.
#include <Eigen/Core>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "common/input_error.hpp"

namespace common {

using Json = nlohmann::json;

/// Reads and parses a JSON file. Throws InputError for a missing file, a directory, a binary or empty
/// file, and for syntax errors (with line:column).
Json readJsonFile(const std::string& path);

/// Parses JSON text; `source` names it in errors (a file path or "--set").
Json parseJsonText(const std::string& text, const std::string& source);

/// Reads a whole text file. Throws InputError if it is missing, a directory, or contains NUL bytes.
/// A gzip file is read decompressed: `path` itself when it ends in ".gz", or `path` + ".gz" when `path` is
/// missing (committed result logs are kept compressed, and every reader of a `.jsonl` reads them unchanged).
std::string readTextFile(const std::string& path);

/// Whether readTextFile(path) finds a file: `path`, or `path` + ".gz".
bool textFileExists(const std::string& path);

/// A path written inside the file `base_file` ("../worlds/peg_ring.json"), as a path from the current
/// directory: relative paths are taken relative to base_file's folder; absolute ones stay. Normalized.
std::string resolveRelativeTo(const std::string& base_file, const std::string& path);

/// A checked view of one JSON object. Every getter records the key as known; finish() rejects the
/// keys that no getter asked for, so a typo in a file is an error rather than a silently ignored key.
/// The viewed JSON must outlive the reader.
class JsonReader {
 public:
  JsonReader(const Json& object, std::string file, std::string key_path = "");

  bool has(const std::string& key) const;

  double number(const std::string& key) const;  ///< finite number
  double number(const std::string& key, double fallback) const;
  double positive(const std::string& key) const;  ///< > 0
  double positive(const std::string& key, double fallback) const;
  double nonNegative(const std::string& key) const;  ///< >= 0
  double nonNegative(const std::string& key, double fallback) const;
  double inRange(const std::string& key, double lo, double hi) const;
  double inRange(const std::string& key, double lo, double hi, double fallback) const;
  long long integer(const std::string& key) const;
  long long integer(const std::string& key, long long fallback) const;
  long long integerInRange(const std::string& key, long long lo, long long hi) const;
  long long integerInRange(const std::string& key, long long lo, long long hi, long long fallback) const;
  bool boolean(const std::string& key) const;
  bool boolean(const std::string& key, bool fallback) const;
  std::string string(const std::string& key) const;
  std::string string(const std::string& key, const std::string& fallback) const;
  /// A string that must be one of `choices`.
  std::string oneOf(const std::string& key, std::initializer_list<const char*> choices) const;
  std::string oneOf(const std::string& key, std::initializer_list<const char*> choices,
                    const std::string& fallback) const;
  /// An array of finite numbers; `size` < 0 accepts any length.
  Eigen::VectorXd vector(const std::string& key, int size = -1) const;
  Eigen::VectorXd vector(const std::string& key, int size, const Eigen::VectorXd& fallback) const;
  std::vector<double> numbers(const std::string& key) const;
  std::vector<std::string> strings(const std::string& key) const;

  JsonReader object(const std::string& key) const;
  /// An array whose elements are objects.
  std::vector<JsonReader> objects(const std::string& key) const;
  /// The raw value, for formats that interpret it themselves. Marks the key as known.
  const Json& raw(const std::string& key) const;

  /// Throws InputError naming the first key that no getter asked for.
  void finish() const;

  /// An error located at `key` of this object (or at the object itself if key is empty).
  InputError error(const std::string& key, const std::string& message) const;
  const std::string& file() const noexcept { return file_; }
  const std::string& keyPath() const noexcept { return path_; }

 private:
  const Json& at(const std::string& key, Json::value_t expected, const char* expected_name) const;
  std::string childPath(const std::string& key) const;

  const Json* object_;
  std::string file_;
  std::string path_;
  mutable std::set<std::string> seen_;
};

/// Applies `key.path=value` to `root` (the CLI's --set). The value is parsed as JSON when it is valid
/// JSON ("0.5", "true", "[1,2]", "\"x\""), otherwise taken as a string. Every parent on the path must
/// exist and be an object (or an array indexed by a number); the leaf may be new.
void applyOverride(Json& root, const std::string& assignment, const std::string& source = "--set");

/// A short, one-line description of a JSON value's type ("number", "string", ...).
const char* jsonTypeName(const Json& value);

/// The JSON library's exception for a document of the wrong shape, in words of ours: "a number where an
/// object or a list was expected" for "[json.exception.type_error.304] cannot use at() with number".
std::string describeJsonShapeError(const Json::exception& e);

}  // namespace common
