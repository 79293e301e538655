#include "harness/session/folder_lock.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>
#include <system_error>

namespace shadecheck {
namespace {

// The whole file, for writing.
struct flock WholeFileWriteLock() {
  struct flock lock {};
  lock.l_type = F_WRLCK;
  lock.l_whence = SEEK_SET;
  lock.l_start = 0;
  lock.l_len = 0;
  return lock;
}

}  // namespace

Result<FolderLock> FolderLock::Acquire(const std::filesystem::path& dir) {
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (error) return Fail("error: cannot create " + dir.string() + ": " + error.message());
  const std::filesystem::path file = dir / kLockFile;
  const int fd = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW, 0644);
  if (fd < 0) {
    return Fail("error: cannot open " + file.string() + ": " + std::strerror(errno));
  }
  struct flock lock = WholeFileWriteLock();
  if (::fcntl(fd, F_SETLK, &lock) == 0) return FolderLock(fd);
  const int lock_error = errno;
  struct flock holder = WholeFileWriteLock();
  const bool known = ::fcntl(fd, F_GETLK, &holder) == 0 && holder.l_type != F_UNLCK;
  ::close(fd);
  if (lock_error != EACCES && lock_error != EAGAIN) {
    return Fail("error: cannot lock " + file.string() + ": " + std::strerror(lock_error));
  }
  return Fail("error: " + dir.string() + " is being written by " +
              (known ? "process " + std::to_string(holder.l_pid) : std::string("another process")) +
              "; wait for it or choose another --report-dir");
}

FolderLock::FolderLock(FolderLock&& other) noexcept : fd_(other.fd_) { other.fd_ = -1; }

FolderLock::~FolderLock() {
  if (fd_ >= 0) ::close(fd_);  // closing the descriptor releases the lock
}

}  // namespace shadecheck
