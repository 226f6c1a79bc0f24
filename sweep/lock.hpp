#pragma once
// Exclusive locks on files, so that two processes on one sweep directory (on one machine or on several that
// share the file system) never settle the same bed or run the same replica.
//
// Open-file-description locks (fcntl F_OFD_SETLK): held by one open file, released when it is closed or its
// process dies however it dies, so a killed sweep leaves nothing to clean up. On NFS they become the server's
// POSIX locks (NFSv4, or v3 with lockd), which is what makes a sweep spread over machines safe.
#include <filesystem>
#include <optional>

namespace gd::sweep {

class Lock {
 public:
  // The lock, or nullopt when another open file (this process's or another's) holds it.
  static std::optional<Lock> try_acquire(const std::filesystem::path& path);
  // Whether someone holds the lock now (for `graindrag status`; the answer may change at once).
  static bool is_held(const std::filesystem::path& path);

  Lock(Lock&& other) noexcept;
  Lock& operator=(Lock&&) = delete;
  Lock(const Lock&) = delete;
  ~Lock();

 private:
  explicit Lock(int fd) : fd_(fd) {}
  int fd_;
};

}  // namespace gd::sweep
