#include "common/input_error.hpp"

#include <sstream>

namespace common {
namespace {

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
  std::string text = out.str();
  // One line, always: a message must never break a log or a terminal row.
  for (char& c : text)
    if (c == '\n' || c == '\r') c = ' ';
  return text;
}

}  // namespace

InputError::InputError(InputLocation where, const std::string& message)
    : std::runtime_error(render(where, message)), where_(std::move(where)), message_(message) {}

}  // namespace common
