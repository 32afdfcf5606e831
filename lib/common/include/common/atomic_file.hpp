#pragma once
// Output files are written whole or not at all: a crash never leaves a half-written result behind.
#include <string>

#include "common/input_error.hpp"

namespace common {

/// The destination the user named cannot be written: its folder is missing, it is a directory, the
/// filesystem is read-only or full. An InputError (the CLI prints it on one line and exits 2): the fix is
/// another --out or freeing space, and what was written before is intact.
class OutputError : public InputError {
 public:
  OutputError(const std::string& path, const std::string& what, int error_number);
};

/// Writes `content` to a temporary file beside `path`, flushes it to disk, then renames it over `path`.
/// On failure the temporary is removed and `path` keeps its old content; throws OutputError.
void writeFileAtomic(const std::string& path, const std::string& content);

/// strerror(error_number) starting in lower case ("no space left on device"), for one-line messages.
std::string describeErrno(int error_number);

}  // namespace common
