#pragma once
// Output files are written whole or not at all: a crash never leaves a half-written result behind.
#include <string>

namespace common {

/// Writes `content` to a temporary file beside `path`, flushes it to disk, then renames it over `path`.
/// Throws std::runtime_error (not InputError: the user's input is not at fault) on I/O failure.
void writeFileAtomic(const std::string& path, const std::string& content);

}  // namespace common
