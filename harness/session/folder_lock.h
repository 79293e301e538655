// One writer per report folder: run, grade and merge hold an exclusive lock on the folder they
// write for as long as they run, so two of them cannot interleave its journal, images and reports.
#pragma once

#include <filesystem>

#include "core/result.h"

namespace shadecheck {

/// The lock file in a report folder. Empty: the holder is found by asking the kernel (F_GETLK).
inline constexpr const char* kLockFile = ".shadecheck.lock";

/// An fcntl write lock on `dir`/kLockFile, released when the object is destroyed or the process
/// ends (a killed run leaves no stale lock). Child processes do not inherit it.
class FolderLock {
 public:
  /// Creates `dir` if missing and locks it, without waiting; fails naming the folder and the pid
  /// of the process holding it ("... is being written by process 4242; wait for it or choose
  /// another --report-dir").
  static Result<FolderLock> Acquire(const std::filesystem::path& dir);

  FolderLock(FolderLock&& other) noexcept;
  FolderLock& operator=(FolderLock&&) = delete;
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;
  ~FolderLock();

 private:
  explicit FolderLock(int fd) : fd_(fd) {}
  int fd_ = -1;
};

}  // namespace shadecheck
