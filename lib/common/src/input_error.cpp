#include "common/input_error.hpp"

#include <sstream>

namespace common {
namespace {

// Length of the well-formed UTF-8 sequence at text[i], or 0 if the bytes there are ill-formed.
std::size_t sequenceLength(std::string_view text, std::size_t i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char b0 = byte(i);
  if (b0 < 0x80) return 1;
  std::size_t n = 0;
  unsigned lo = 0x80, hi = 0xBF;  // the range of the second byte
  if (b0 >= 0xC2 && b0 <= 0xDF) n = 2;
  else if (b0 >= 0xE0 && b0 <= 0xEF) n = 3, lo = b0 == 0xE0 ? 0xA0 : 0x80, hi = b0 == 0xED ? 0x9F : 0xBF;
  else if (b0 >= 0xF0 && b0 <= 0xF4) n = 4, lo = b0 == 0xF0 ? 0x90 : 0x80, hi = b0 == 0xF4 ? 0x8F : 0xBF;
  else return 0;
  if (i + n > text.size()) return 0;
  if (byte(i + 1) < lo || byte(i + 1) > hi) return 0;
  for (std::size_t k = 2; k < n; ++k)
    if (byte(i + k) < 0x80 || byte(i + k) > 0xBF) return 0;
  return n;
}

std::string render(const InputLocation& where, const std::string& message) {
  std::ostringstream out;
  if (!where.file.empty()) {
    out << where.file;
    if (where.line > 0) {
      out << ':' << where.line;
      if (where.column > 0) out << ':' << where.column;
    }
    out << ": ";
  }
  if (!where.key_path.empty()) out << "key '" << where.key_path << "': ";
  out << message;
  // One line, always: a message must never break a log or a terminal row. And valid UTF-8: it may quote a
  // file's bytes (a CSV header), and it ends up in JSON (a run's .failed file, summary.json).
  const std::string raw = out.str();
  std::string text;
  text.reserve(raw.size());
  for (std::size_t i = 0; i < raw.size();) {
    const std::size_t n = sequenceLength(raw, i);
    if (n == 0) {
      text += "\xEF\xBF\xBD";  // U+FFFD
      ++i;
      continue;
    }
    const char c = raw[i];
    if (n == 1 && (c == '\n' || c == '\r')) text += ' ';
    else text.append(raw, i, n);
    i += n;
  }
  return text;
}

}  // namespace

std::size_t invalidUtf8At(std::string_view text) {
  for (std::size_t i = 0; i < text.size();) {
    const std::size_t n = sequenceLength(text, i);
    if (n == 0) return i;
    i += n;
  }
  return std::string::npos;
}

bool isValidUtf8(std::string_view text) { return invalidUtf8At(text) == std::string::npos; }

InputError::InputError(InputLocation where, const std::string& message)
    : std::runtime_error(render(where, message)), where_(std::move(where)), message_(message) {}

}  // namespace common
