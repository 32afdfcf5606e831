#pragma once
// One writer per result directory: an exclusive flock(2) on DIR/.lock, held for as long as the DirLock
// lives (the lock is the kernel's, so a killed holder never leaves a stale one behind). The file holds
// the holder's pid, which a refused process names in its error.
#include <string>

namespace common {

class DirLock {
 public:
  /// Creates `dir` (and its parents) if it is missing, then takes its lock without waiting. Throws
  /// InputError naming `dir` and the holder's pid if another process holds it, OutputError if the
  /// folder cannot be created (a file in the way, a read-only filesystem).
  static DirLock acquire(const std::string& dir);

  DirLock(DirLock&& other) noexcept;
  DirLock& operator=(DirLock&&) = delete;
  DirLock(const DirLock&) = delete;
  DirLock& operator=(const DirLock&) = delete;
  /// Removes the lock file and releases the lock. Children forked meanwhile close their copy of the
  /// descriptor at once (pthread_atfork), so the lock is the taking process's alone.
  ~DirLock();

  /// Whether acquire() created the folder.
  bool createdDir() const noexcept { return !created_.empty(); }
  const std::string& dir() const noexcept { return dir_; }
  /// Releases the lock and, if acquire() created the folder (or parents of it) and no file but the lock
  /// was written into it since (empty subfolders aside), removes what it created: a command that failed
  /// leaves nothing behind.
  void releaseAndRemoveIfUnused();

  /// Name of the lock file inside the folder.
  static constexpr const char* kFileName = ".lock";

 private:
  DirLock(std::string dir, int fd, std::string created) : dir_(std::move(dir)), fd_(fd), created_(std::move(created)) {}
  void release() noexcept;

  std::string dir_;
  int fd_ = -1;
  std::string created_;  // the outermost folder acquire() created ("" if none)
  int owner_pid_ = 0;
};

}  // namespace common
