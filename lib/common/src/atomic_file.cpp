#include "common/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>

namespace common {

std::string describeErrno(int error_number) {
  std::string text = std::strerror(error_number);
  if (!text.empty()) text[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(text[0])));
  return text;
}

OutputError::OutputError(const std::string& path, const std::string& what, int error_number)
    : InputError({path, 0, 0, ""}, what + ": " + describeErrno(error_number)) {}

void writeFileAtomic(const std::string& path, const std::string& content) {
  if (path.empty()) throw InputError({}, "empty output path");
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) {
    if (errno == ENOENT) throw InputError({path, 0, 0, ""}, "cannot create the file: its folder does not exist");
    throw OutputError(path, "cannot create the file", errno);
  }
  const auto fail = [&](const char* what) {
    const int error_number = errno;
    ::close(fd);
    ::unlink(tmp.c_str());
    throw OutputError(path, what, error_number);
  };
  std::size_t written = 0;
  while (written < content.size()) {
    const ssize_t n = ::write(fd, content.data() + written, content.size() - written);
    if (n < 0) {
      if (errno == EINTR) continue;
      fail("write failed");
    }
    written += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0) fail("flushing failed");
  if (::close(fd) != 0) {
    const int error_number = errno;
    ::unlink(tmp.c_str());
    throw OutputError(path, "flushing failed", error_number);
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const int error_number = errno;
    ::unlink(tmp.c_str());
    throw OutputError(path, "cannot replace the file", error_number);
  }
}

}  // namespace common
