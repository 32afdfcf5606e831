#pragma once
// What sits at a path the user gave, asked without exceptions. The throwing std::filesystem overloads
// (exists, is_regular_file, is_directory, ...) throw filesystem_error for paths the OS refuses to look up
// (a segment over NAME_MAX, a loop of links, a folder without search permission): that text names no key
// and escapes a parser's one-line error. Parsers ask here and turn the answer into their own error.
#include <string>
#include <vector>

namespace common {

enum class PathKind {
  missing,       ///< nothing there (ENOENT, or a parent that is not a folder)
  regular_file,  ///< a file, or a link to one
  directory,     ///< a folder, or a link to one
  other,         ///< a socket, FIFO, device...
  unreadable     ///< the OS refused to say (see PathProbe::reason)
};

struct PathProbe {
  PathKind kind = PathKind::missing;
  std::string reason;  ///< the OS's words when kind == unreadable ("File name too long"), else empty
};

/// Never throws (bar std::bad_alloc).
PathProbe probePath(const std::string& path);

inline bool isRegularFile(const std::string& path) { return probePath(path).kind == PathKind::regular_file; }
inline bool isDirectory(const std::string& path) { return probePath(path).kind == PathKind::directory; }
inline bool pathExists(const std::string& path) {
  const PathKind k = probePath(path).kind;
  return k != PathKind::missing && k != PathKind::unreadable;
}

/// The entries of folder `dir` (full paths, in directory order). An empty list if `dir` is not a folder;
/// InputError naming `dir` if the OS refuses to list it.
std::vector<std::string> folderEntries(const std::string& dir);
/// True if `dir` is a folder with entries (false if it is missing, a file or empty).
bool folderHoldsEntries(const std::string& dir);
/// create_directories, with the OS's refusal as an OutputError naming `dir`.
void makeFolders(const std::string& dir);
/// Removes the file `path` if it is there; the OS's refusal is an OutputError naming it.
void removeFileIfPresent(const std::string& path);

/// "file not found: P", "is a directory, expected a file: P", "cannot be looked up (File name too long): P":
/// why `probe` of `path` is not a regular file, for the caller's InputError.
std::string whyNotAFile(const PathProbe& probe, const std::string& path);

}  // namespace common
