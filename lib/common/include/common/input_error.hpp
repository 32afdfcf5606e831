#pragma once
// The one error type for bad user input (files and flags). The CLI prints what() on one line and exits 2.
#include <stdexcept>
#include <string>
#include <string_view>

namespace common {

/// Where in the user's input a problem sits. Any part may be empty.
struct InputLocation {
  std::string file;      ///< path as the user gave it
  int line = 0;          ///< 1-based; 0 = unknown
  int column = 0;        ///< 1-based; 0 = unknown
  std::string key_path;  ///< JSON key path such as "world.ring.inner_diameter_m" or "trials[3].seed"
};

/// A problem with user input, rendered as `file:line:col: key 'a.b': message` (absent parts are left out),
/// on one line and as valid UTF-8 (line breaks become spaces, ill-formed bytes U+FFFD).
class InputError : public std::runtime_error {
 public:
  InputError(InputLocation where, const std::string& message);

  const InputLocation& where() const noexcept { return where_; }
  const std::string& message() const noexcept { return message_; }

 private:
  InputLocation where_;
  std::string message_;
};

/// True if `text` is well-formed UTF-8 (no overlong forms, surrogates or code points above U+10FFFF).
bool isValidUtf8(std::string_view text);
/// Offset of the first ill-formed byte of `text`, or std::string::npos if it is valid UTF-8.
std::size_t invalidUtf8At(std::string_view text);

/// Exit code of the CLI for bad input.
inline constexpr int kExitBadInput = 2;

}  // namespace common
