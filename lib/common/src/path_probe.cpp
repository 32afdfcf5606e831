#include "common/path_probe.hpp"

#include <filesystem>
#include <system_error>

#include "common/atomic_file.hpp"
#include "common/input_error.hpp"

namespace common {

PathProbe probePath(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  // status() reports "does not exist" as file_not_found with ec set; ENOTDIR (a parent that is a file) is a
  // missing path too, as open(2) would see it.
  if (ec && ec != std::errc::no_such_file_or_directory && ec != std::errc::not_a_directory)
    return {PathKind::unreadable, describeErrno(ec.value())};
  switch (status.type()) {
    case fs::file_type::not_found:
    case fs::file_type::none: return {PathKind::missing, {}};
    case fs::file_type::regular: return {PathKind::regular_file, {}};
    case fs::file_type::directory: return {PathKind::directory, {}};
    default: return {PathKind::other, {}};
  }
}

std::vector<std::string> folderEntries(const std::string& dir) {
  namespace fs = std::filesystem;
  std::vector<std::string> entries;
  if (!isDirectory(dir)) return entries;
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) entries.push_back(it->path().string());
  if (ec) throw InputError({dir, 0, 0, ""}, "cannot list the folder: " + describeErrno(ec.value()));
  return entries;
}

bool folderHoldsEntries(const std::string& dir) {
  namespace fs = std::filesystem;
  if (!isDirectory(dir)) return false;
  std::error_code ec;
  const fs::directory_iterator it(dir, ec);
  if (ec) throw InputError({dir, 0, 0, ""}, "cannot list the folder: " + describeErrno(ec.value()));
  return it != fs::directory_iterator();
}

void makeFolders(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw OutputError(dir, "cannot create the folder", ec.value());
}

void removeFileIfPresent(const std::string& path) {
  std::error_code ec;
  std::filesystem::remove(path, ec);
  if (ec && ec != std::errc::no_such_file_or_directory) throw OutputError(path, "cannot remove", ec.value());
}

std::string whyNotAFile(const PathProbe& probe, const std::string& path) {
  switch (probe.kind) {
    case PathKind::missing: return "file not found: " + path;
    case PathKind::directory: return "is a directory, expected a file: " + path;
    case PathKind::unreadable: return "cannot be looked up (" + probe.reason + "): " + path;
    case PathKind::other: return "not a regular file: " + path;
    case PathKind::regular_file: break;
  }
  return {};
}

}  // namespace common
