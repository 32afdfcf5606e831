#include "common/dir_lock.hpp"

#include <fcntl.h>
#include <pthread.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <thread>

#include "common/atomic_file.hpp"
#include "common/input_error.hpp"
#include "common/path_probe.hpp"

namespace common {
namespace {

namespace fs = std::filesystem;

// The pid the holder wrote into the lock file; it writes it right after taking the lock, so a reader
// that comes in between waits a moment. 0 if none appears.
long holderPid(const std::string& lock_path) {
  for (int attempt = 0; attempt < 50; ++attempt) {
    const int fd = ::open(lock_path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd >= 0) {
      char text[32] = {};
      const ssize_t n = ::read(fd, text, sizeof text - 1);
      ::close(fd);
      if (n > 0) return std::strtol(text, nullptr, 10);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(4));
  }
  return 0;
}

// The lock file still is `fd`'s inode: a holder that finished unlinks it, and a process that opened it
// just before must then start over on a fresh file.
bool stillLinked(int fd, const std::string& lock_path) {
  struct stat held {}, named {};
  return ::fstat(fd, &held) == 0 && ::stat(lock_path.c_str(), &named) == 0 && held.st_ino == named.st_ino &&
         held.st_dev == named.st_dev;
}

// Lock descriptors of this process. Forked children (the batch runs each run in one) close them at
// once: a lock must not outlive its holder in a child that is still being torn down.
constexpr int kMaxLocks = 4;
std::atomic<int> g_lock_fds[kMaxLocks] = {-1, -1, -1, -1};

void closeLocksInChild() {
  for (auto& fd : g_lock_fds)
    if (const int f = fd.exchange(-1); f >= 0) ::close(f);
}

void remember(int fd) {
  static const bool registered = ::pthread_atfork(nullptr, nullptr, closeLocksInChild) == 0;
  (void)registered;
  for (auto& slot : g_lock_fds) {
    int empty = -1;
    if (slot.compare_exchange_strong(empty, fd)) return;
  }
}

void forget(int fd) {
  for (auto& slot : g_lock_fds) {
    int expected = fd;
    if (slot.compare_exchange_strong(expected, -1)) return;
  }
}

}  // namespace

DirLock DirLock::acquire(const std::string& dir) {
  if (dir.empty()) throw InputError({}, "empty result directory path");
  std::error_code ec;
  fs::path top;  // the outermost folder this call creates, if any: what a failed command removes again
  for (fs::path p = fs::absolute(dir).lexically_normal(); !p.empty() && !fs::exists(p, ec); p = p.parent_path()) {
    top = p;
    if (p == p.parent_path()) break;
  }
  fs::create_directories(dir, ec);
  if (ec) throw OutputError(dir, "cannot create the result directory", ec.value());
  if (!isDirectory(dir)) throw InputError({dir, 0, 0, ""}, "exists and is not a directory");
  const std::string lock_path = (fs::path(dir) / kFileName).string();
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(2);
  while (true) {
    const int fd = ::open(lock_path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0) throw OutputError(lock_path, "cannot create the lock file", errno);
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
      const int error_number = errno;
      ::close(fd);
      if (error_number != EWOULDBLOCK) throw OutputError(lock_path, "cannot lock", error_number);
      const long pid = holderPid(lock_path);
      // The holder named in the file is gone, yet the lock is held: a run child it forked still has the
      // descriptor, for the moment between fork() and closing it (a kill -9 of the batch then leaves the
      // child to notice alone). It lets go within milliseconds; wait for that rather than refuse.
      if (pid > 0 && ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH &&
          std::chrono::steady_clock::now() < give_up) {
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
        continue;
      }
      throw InputError({dir, 0, 0, ""}, "in use by another harness process (pid " +
                                            (pid > 0 ? std::to_string(pid) : std::string("unknown")) +
                                            "): one writer per result directory; wait for it or choose another --out");
    }
    if (!stillLinked(fd, lock_path)) {
      ::close(fd);
      continue;
    }
    const std::string pid = std::to_string(::getpid()) + "\n";
    if (::ftruncate(fd, 0) != 0 || ::pwrite(fd, pid.data(), pid.size(), 0) != static_cast<ssize_t>(pid.size())) {
      const int error_number = errno;
      ::close(fd);
      throw OutputError(lock_path, "cannot write the lock file", error_number);
    }
    remember(fd);
    DirLock lock(dir, fd, top.string());
    lock.owner_pid_ = ::getpid();
    return lock;
  }
}

DirLock::DirLock(DirLock&& other) noexcept
    : dir_(std::move(other.dir_)), fd_(other.fd_), created_(other.created_), owner_pid_(other.owner_pid_) {
  other.fd_ = -1;
}

DirLock::~DirLock() { release(); }

void DirLock::release() noexcept {
  if (fd_ < 0 || ::getpid() != owner_pid_) return;
  ::unlink((fs::path(dir_) / kFileName).c_str());  // while still held: a waiting opener sees it gone
  forget(fd_);
  ::close(fd_);
  fd_ = -1;
}

void DirLock::releaseAndRemoveIfUnused() {
  if (fd_ < 0 || ::getpid() != owner_pid_) return;
  bool unused = !created_.empty();
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(created_, ec); unused && !ec && it != fs::recursive_directory_iterator();
       it.increment(ec))
    if (!it->is_directory() && it->path().filename() != kFileName) unused = false;
  if (ec) unused = false;
  if (unused) {
    fs::remove_all(created_, ec);  // everything in it is this process's: it created the folder and held the lock
    forget(fd_);
    ::close(fd_);
    fd_ = -1;
    return;
  }
  release();
}

}  // namespace common
