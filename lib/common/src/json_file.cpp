#include "common/json_file.hpp"

#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <zlib.h>

#include "common/path_probe.hpp"

namespace common {
namespace {

bool endsWith(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// A whole gzip stream (or several concatenated, as `gzip` appends them), decompressed.
std::string gunzip(const std::string& bytes, const std::string& path) {
  std::string out;
  z_stream z{};
  if (inflateInit2(&z, 15 + 32) != Z_OK) throw InputError({path, 0, 0, ""}, "cannot start gzip decompression");
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(bytes.data()));
  z.avail_in = static_cast<uInt>(bytes.size());
  char chunk[1 << 16];
  int rc = Z_OK;
  while (true) {
    z.next_out = reinterpret_cast<Bytef*>(chunk);
    z.avail_out = sizeof chunk;
    rc = inflate(&z, Z_NO_FLUSH);
    out.append(chunk, sizeof chunk - z.avail_out);
    if (rc == Z_STREAM_END && z.avail_in > 0) {
      inflateReset(&z);  // the next member of a multi-member file
      continue;
    }
    if (rc != Z_OK) break;
  }
  inflateEnd(&z);
  if (rc != Z_STREAM_END) throw InputError({path, 0, 0, ""}, "not a complete gzip file (truncated or corrupt)");
  return out;
}

std::string quoteList(std::initializer_list<const char*> choices) {
  std::string out;
  for (const char* c : choices) {
    if (!out.empty()) out += ", ";
    out += '\'';
    out += c;
    out += '\'';
  }
  return out;
}

std::string describe(const Json& value) {
  std::string text = value.dump(-1, ' ', false, Json::error_handler_t::replace);
  if (text.size() > 40) text = text.substr(0, 37) + "...";
  return std::string(jsonTypeName(value)) + " " + text;
}

// nlohmann reports the byte offset of a syntax error; users want line and column.
InputLocation locateByte(const std::string& source, const std::string& text, std::size_t byte) {
  InputLocation where{source, 1, 1, ""};
  const std::size_t end = std::min(byte > 0 ? byte - 1 : 0, text.size());
  for (std::size_t i = 0; i < end; ++i) {
    if (text[i] == '\n') {
      ++where.line;
      where.column = 1;
    } else {
      ++where.column;
    }
  }
  return where;
}

}  // namespace

const char* jsonTypeName(const Json& value) {
  switch (value.type()) {
    case Json::value_t::null: return "null";
    case Json::value_t::boolean: return "boolean";
    case Json::value_t::number_integer:
    case Json::value_t::number_unsigned: return "integer";
    case Json::value_t::number_float: return "number";
    case Json::value_t::string: return "string";
    case Json::value_t::array: return "array";
    case Json::value_t::object: return "object";
    default: return "binary";
  }
}

std::string describeJsonShapeError(const Json::exception& e) {
  const std::string what = e.what();
  const auto tag_end = what.find("] ");
  const std::string text = tag_end == std::string::npos ? what : what.substr(tag_end + 2);
  const auto after = [&](const std::string& prefix) {
    return text.rfind(prefix, 0) == 0 ? text.substr(prefix.size()) : std::string();
  };
  // The library's wording for its ids (nlohmann/json 3.x): 304/305 a lookup on a scalar, 302 a get<T>() of
  // another type, 403 a missing key, 401 an index past the end.
  if (const std::string t = after("cannot use at() with "); !t.empty()) return "a " + t + " where an object or a list was expected";
  if (const std::string t = after("cannot use operator[] with a string argument with "); !t.empty())
    return "a " + t + " where an object was expected";
  if (const std::string t = after("type must be "); !t.empty()) {
    const auto but = t.find(", but is ");
    if (but != std::string::npos) return "a " + t.substr(but + 9) + " where a " + t.substr(0, but) + " was expected";
  }
  if (const std::string t = after("key "); !t.empty() && t.size() > 10 && t.substr(t.size() - 10) == " not found")
    return "key " + t.substr(0, t.size() - 10) + " missing";
  if (const std::string t = after("array index "); !t.empty()) {
    const auto sp = t.find(' ');
    return "a list too short (no element " + t.substr(0, sp) + ")";
  }
  if (e.id >= 300 && e.id < 400) return "a value of the wrong type";
  return "a value of the wrong shape";
}

std::string resolveRelativeTo(const std::string& base_file, const std::string& path) {
  namespace fs = std::filesystem;
  const fs::path p(path);
  if (p.is_absolute()) return p.lexically_normal().string();
  return (fs::path(base_file).parent_path() / p).lexically_normal().string();
}

bool textFileExists(const std::string& path) { return isRegularFile(path) || isRegularFile(path + ".gz"); }

std::string readTextFile(const std::string& given) {
  const bool compressed_copy = !endsWith(given, ".gz") && probePath(given).kind == PathKind::missing && isRegularFile(given + ".gz");
  const std::string path = compressed_copy ? given + ".gz" : given;
  const PathProbe probe = probePath(path);
  if (probe.kind == PathKind::missing) throw InputError({path, 0, 0, ""}, "file not found");
  if (probe.kind == PathKind::directory) throw InputError({path, 0, 0, ""}, "is a directory, expected a file");
  if (probe.kind == PathKind::unreadable) throw InputError({path, 0, 0, ""}, "cannot be looked up: " + probe.reason);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError({path, 0, 0, ""}, "cannot open file for reading");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  std::string text = buffer.str();
  if (endsWith(path, ".gz")) text = gunzip(text, path);
  if (text.find('\0') != std::string::npos)
    throw InputError({path, 0, 0, ""}, "contains NUL bytes: a binary file, expected text");
  return text;
}

namespace {

// Builds the document from nlohmann's SAX events so that what the DOM parser accepts silently or reports
// without a place is an InputError with one: a key given twice in one object (the DOM keeps the last),
// and a number that overflows a double (out_of_range.406, which carries no position).
class CheckedDomBuilder {
 public:
  CheckedDomBuilder(const std::string& source, const std::string& text) : source_(source), text_(text) {}

  Json result;

  bool null() { return put(Json(nullptr)); }
  bool boolean(bool v) { return put(Json(v)); }
  bool number_integer(Json::number_integer_t v) { return put(Json(v)); }
  bool number_unsigned(Json::number_unsigned_t v) { return put(Json(v)); }
  bool number_float(Json::number_float_t v, const Json::string_t&) { return put(Json(v)); }
  bool string(Json::string_t& v) { return put(Json(std::move(v))); }
  bool binary(Json::binary_t& v) { return put(Json::binary(std::move(v))); }
  bool start_object(std::size_t) { return open(Json::object()); }
  bool start_array(std::size_t) { return open(Json::array()); }
  bool end_object() { return close(); }
  bool end_array() { return close(); }
  bool key(Json::string_t& k) {
    Frame& f = stack_.back();
    if (f.node->contains(k)) throw InputError({source_, 0, 0, pathTo(k)}, "duplicate key: given twice in the same object");
    f.key = std::move(k);
    return true;
  }
  bool parse_error(std::size_t byte, const std::string& token, const Json::exception& e) {
    if (e.id == 406) {  // out_of_range.406: a number beyond the range of a double
      std::string shown = token.size() > 40 ? token.substr(0, 37) + "..." : token;
      throw InputError(locateByte(source_, text_, byte), "number '" + shown + "' is out of the range of a double");
    }
    // e.what() is "[json.exception.parse_error.101] parse error at line 1, column 2: syntax error ...";
    // keep only the part after the location, which says what was expected.
    const std::string what = e.what();
    const auto colon = what.find(": ", what.find("parse error"));
    const std::string detail = colon == std::string::npos ? what : what.substr(colon + 2);
    throw InputError(locateByte(source_, text_, byte), "invalid JSON: " + detail);
  }

 private:
  struct Frame {
    Json* node;
    std::string key;  // of the value being read, in an object
  };

  std::string pathTo(const std::string& leaf) const {
    std::string path;
    for (std::size_t i = 0; i < stack_.size(); ++i) {
      const Frame& f = stack_[i];
      const bool last = i + 1 == stack_.size();
      if (f.node->is_object()) {
        const std::string& k = last ? leaf : f.key;
        path += path.empty() ? k : "." + k;
      } else if (!last) {
        path += "[" + std::to_string(f.node->size() - 1) + "]";  // the open element is the last one
      }
    }
    return path;
  }
  Json* place(Json&& value) {
    if (stack_.empty()) {
      result = std::move(value);
      return &result;
    }
    Frame& f = stack_.back();
    if (f.node->is_array()) {
      f.node->push_back(std::move(value));
      return &f.node->back();
    }
    return &((*f.node)[f.key] = std::move(value));
  }
  bool put(Json&& value) {
    place(std::move(value));
    return true;
  }
  bool open(Json&& container) {
    // Writing and reading documents recurses per level: bound it far above any real file.
    if (stack_.size() >= kMaxDepth)
      throw InputError({source_, 0, 0, pathTo(stack_.back().node->is_object() ? stack_.back().key : "")},
                       "nested deeper than " + std::to_string(kMaxDepth) + " levels");
    stack_.push_back({place(std::move(container)), {}});
    return true;
  }
  bool close() {
    stack_.pop_back();
    return true;
  }

  static constexpr std::size_t kMaxDepth = 256;
  const std::string& source_;
  const std::string& text_;
  std::vector<Frame> stack_;
};

}  // namespace

Json parseJsonText(const std::string& text, const std::string& source) {
  if (text.find_first_not_of(" \t\r\n") == std::string::npos)
    throw InputError({source, 0, 0, ""}, "is empty, expected a JSON document");
  CheckedDomBuilder builder(source, text);
  Json::sax_parse(text, &builder);
  return std::move(builder.result);
}

Json readJsonFile(const std::string& path) { return parseJsonText(readTextFile(path), path); }

JsonReader::JsonReader(const Json& object, std::string file, std::string key_path)
    : object_(&object), file_(std::move(file)), path_(std::move(key_path)) {
  if (!object_->is_object())
    throw InputError({file_, 0, 0, path_}, std::string("expected an object, found ") + describe(*object_));
}

std::string JsonReader::childPath(const std::string& key) const {
  if (key.empty()) return path_;
  return path_.empty() ? key : path_ + "." + key;
}

InputError JsonReader::error(const std::string& key, const std::string& message) const {
  return InputError({file_, 0, 0, childPath(key)}, message);
}

bool JsonReader::has(const std::string& key) const {
  seen_.insert(key);
  return object_->contains(key);
}

const Json& JsonReader::at(const std::string& key, Json::value_t expected, const char* expected_name) const {
  seen_.insert(key);
  const auto it = object_->find(key);
  if (it == object_->end()) throw error(key, std::string("missing, expected ") + expected_name);
  const bool is_number = expected == Json::value_t::number_float && it->is_number();
  const bool is_integer = expected == Json::value_t::number_integer && it->is_number_integer();
  if (!is_number && !is_integer && it->type() != expected)
    throw error(key, std::string("expected ") + expected_name + ", found " + describe(*it));
  return *it;
}

double JsonReader::number(const std::string& key) const {
  const double v = at(key, Json::value_t::number_float, "a number").get<double>();
  if (!std::isfinite(v)) throw error(key, "expected a finite number");
  return v;
}
double JsonReader::number(const std::string& key, double fallback) const {
  return has(key) ? number(key) : fallback;
}
double JsonReader::positive(const std::string& key) const {
  const double v = number(key);
  if (!(v > 0)) throw error(key, "expected a number > 0, found " + std::to_string(v));
  return v;
}
double JsonReader::positive(const std::string& key, double fallback) const {
  return has(key) ? positive(key) : fallback;
}
double JsonReader::nonNegative(const std::string& key) const {
  const double v = number(key);
  if (!(v >= 0)) throw error(key, "expected a number >= 0, found " + std::to_string(v));
  return v;
}
double JsonReader::nonNegative(const std::string& key, double fallback) const {
  return has(key) ? nonNegative(key) : fallback;
}
double JsonReader::inRange(const std::string& key, double lo, double hi) const {
  const double v = number(key);
  if (v < lo || v > hi) {
    std::ostringstream msg;
    msg << "expected a number in [" << lo << ", " << hi << "], found " << v;
    throw error(key, msg.str());
  }
  return v;
}
double JsonReader::inRange(const std::string& key, double lo, double hi, double fallback) const {
  return has(key) ? inRange(key, lo, hi) : fallback;
}
long long JsonReader::integer(const std::string& key) const {
  return at(key, Json::value_t::number_integer, "an integer").get<long long>();
}
long long JsonReader::integer(const std::string& key, long long fallback) const {
  return has(key) ? integer(key) : fallback;
}
long long JsonReader::integerInRange(const std::string& key, long long lo, long long hi) const {
  const long long v = integer(key);
  if (v < lo || v > hi)
    throw error(key, "expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) +
                         "], found " + std::to_string(v));
  return v;
}
long long JsonReader::integerInRange(const std::string& key, long long lo, long long hi,
                                     long long fallback) const {
  return has(key) ? integerInRange(key, lo, hi) : fallback;
}
bool JsonReader::boolean(const std::string& key) const {
  return at(key, Json::value_t::boolean, "true or false").get<bool>();
}
bool JsonReader::boolean(const std::string& key, bool fallback) const {
  return has(key) ? boolean(key) : fallback;
}
std::string JsonReader::string(const std::string& key) const {
  return at(key, Json::value_t::string, "a string").get<std::string>();
}
std::string JsonReader::string(const std::string& key, const std::string& fallback) const {
  return has(key) ? string(key) : fallback;
}
std::string JsonReader::oneOf(const std::string& key, std::initializer_list<const char*> choices) const {
  const std::string v = string(key);
  for (const char* c : choices)
    if (v == c) return v;
  throw error(key, "expected one of " + quoteList(choices) + ", found '" + v + "'");
}
std::string JsonReader::oneOf(const std::string& key, std::initializer_list<const char*> choices,
                              const std::string& fallback) const {
  return has(key) ? oneOf(key, choices) : fallback;
}

std::vector<double> JsonReader::numbers(const std::string& key) const {
  const Json& arr = at(key, Json::value_t::array, "an array of numbers");
  std::vector<double> out;
  out.reserve(arr.size());
  for (std::size_t i = 0; i < arr.size(); ++i) {
    const std::string item = key + "[" + std::to_string(i) + "]";
    if (!arr[i].is_number()) throw error(item, "expected a number, found " + describe(arr[i]));
    const double v = arr[i].get<double>();
    if (!std::isfinite(v)) throw error(item, "expected a finite number");
    out.push_back(v);
  }
  return out;
}

Eigen::VectorXd JsonReader::vector(const std::string& key, int size) const {
  const std::vector<double> values = numbers(key);
  if (size >= 0 && values.size() != static_cast<std::size_t>(size))
    throw error(key, "expected " + std::to_string(size) + " numbers, found " + std::to_string(values.size()));
  return Eigen::Map<const Eigen::VectorXd>(values.data(), static_cast<Eigen::Index>(values.size()));
}
Eigen::VectorXd JsonReader::vector(const std::string& key, int size, const Eigen::VectorXd& fallback) const {
  return has(key) ? vector(key, size) : fallback;
}

std::vector<std::string> JsonReader::strings(const std::string& key) const {
  const Json& arr = at(key, Json::value_t::array, "an array of strings");
  std::vector<std::string> out;
  for (std::size_t i = 0; i < arr.size(); ++i) {
    if (!arr[i].is_string())
      throw error(key + "[" + std::to_string(i) + "]", "expected a string, found " + describe(arr[i]));
    out.push_back(arr[i].get<std::string>());
  }
  return out;
}

JsonReader JsonReader::object(const std::string& key) const {
  return JsonReader(at(key, Json::value_t::object, "an object"), file_, childPath(key));
}

std::vector<JsonReader> JsonReader::objects(const std::string& key) const {
  const Json& arr = at(key, Json::value_t::array, "an array of objects");
  std::vector<JsonReader> out;
  out.reserve(arr.size());
  for (std::size_t i = 0; i < arr.size(); ++i)
    out.emplace_back(arr[i], file_, childPath(key) + "[" + std::to_string(i) + "]");
  return out;
}

const Json& JsonReader::raw(const std::string& key) const {
  seen_.insert(key);
  const auto it = object_->find(key);
  if (it == object_->end()) throw error(key, "missing");
  return *it;
}

void JsonReader::finish() const {
  for (const auto& item : object_->items())
    if (seen_.count(item.key()) == 0) throw error(item.key(), "unknown key");
}

void applyOverride(Json& root, const std::string& assignment, const std::string& source) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError({source, 0, 0, ""}, "expected key.path=value, found '" + assignment + "'");
  const std::string path = assignment.substr(0, eq);
  const std::string text = assignment.substr(eq + 1);

  if (!isValidUtf8(assignment)) throw InputError({source, 0, 0, ""}, "not valid UTF-8: '" + assignment + "'");
  Json value;
  const bool numeric = !text.empty() && (std::isdigit(static_cast<unsigned char>(text[0])) || text[0] == '-');
  if (Json::accept(text) || numeric)
    value = parseJsonText(text, source + " " + path);  // a number beyond a double's range is an error, not a word
  else
    value = text;  // a bare word such as hunt_crossley is a string

  Json* node = &root;
  std::string walked;
  std::size_t start = 0;
  while (true) {
    const auto dot = path.find('.', start);
    const std::string part = path.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    if (part.empty()) throw InputError({source, 0, 0, path}, "empty component in key path");
    const bool last = dot == std::string::npos;
    walked = walked.empty() ? part : walked + "." + part;
    if (node->is_array()) {
      char* end = nullptr;
      const unsigned long index = std::strtoul(part.c_str(), &end, 10);
      if (*end != '\0' || index >= node->size())
        throw InputError({source, 0, 0, walked}, "not a valid index into an array of " +
                                                     std::to_string(node->size()));
      node = &(*node)[index];
    } else if (node->is_object()) {
      if (last) {
        (*node)[part] = value;
        return;
      }
      const auto it = node->find(part);
      if (it == node->end()) throw InputError({source, 0, 0, walked}, "no such key to override");
      node = &*it;
    } else {
      throw InputError({source, 0, 0, walked}, std::string("cannot descend into a ") + jsonTypeName(*node));
    }
    if (last) {
      *node = value;
      return;
    }
    start = dot + 1;
  }
}

}  // namespace common
