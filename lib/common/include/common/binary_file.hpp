#pragma once
// Whole binary files (recordings, .btlog): readTextFile refuses NUL bytes, these do not.
#include <string>

namespace common {

/// The bytes of `path`. Throws InputError if it is missing or a directory.
std::string readBinaryFile(const std::string& path);

}  // namespace common
