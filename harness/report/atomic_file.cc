#include "harness/report/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstddef>
#include <cstdio>
#include <string>
#include <system_error>

#include "harness/report/report.h"

namespace shadecheck {
namespace {

namespace fs = std::filesystem;

constexpr std::string_view kTemporarySuffix = ".tmp";  // beside its target, renamed over it
constexpr mode_t kFileMode = 0644;

std::string SystemError(const fs::path& path, std::string_view what, int error_number) {
  return path.string() + ": " + std::string(what) + ": " +
         std::generic_category().message(error_number);
}

}  // namespace

Result<void> CreateFolder(const fs::path& dir) {
  std::error_code error;
  fs::create_directories(dir, error);
  if (error) {
    return Fail(dir.string() + ": cannot create folder: " + error.message());
  }
  if (!fs::is_directory(dir, error)) {
    return Fail(dir.string() +
                ": cannot create folder: " + std::generic_category().message(ENOTDIR));
  }
  return {};
}

Result<void> WriteFileAtomically(const fs::path& file, std::string_view bytes) {
  fs::path temporary = file;
  temporary += kTemporarySuffix;
  const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, kFileMode);
  if (fd < 0) {
    return Fail(SystemError(temporary, "cannot create file", errno));
  }
  std::size_t written = 0;
  while (written < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + written, bytes.size() - written);
    if (n < 0 && errno == EINTR) {
      continue;
    }
    if (n < 0) {
      const int error_number = errno;
      ::close(fd);
      ::unlink(temporary.c_str());
      return Fail(SystemError(temporary, "cannot write", error_number));
    }
    written += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0) {
    const int error_number = errno;
    ::close(fd);
    ::unlink(temporary.c_str());
    return Fail(SystemError(temporary, "cannot sync", error_number));
  }
  if (::close(fd) != 0) {
    const int error_number = errno;
    ::unlink(temporary.c_str());
    return Fail(SystemError(temporary, "cannot close", error_number));
  }
  if (::rename(temporary.c_str(), file.c_str()) != 0) {
    const int error_number = errno;
    ::unlink(temporary.c_str());
    return Fail(SystemError(file, "cannot rename the temporary file to it", error_number));
  }
  return {};
}

void RemoveStaleTemporaries(const fs::path& dir) {
  for (const fs::path& folder : {dir, dir / kImagesFolder}) {
    std::error_code error;
    for (fs::directory_iterator it(folder, error), end; !error && it != end; it.increment(error)) {
      if (it->path().extension() == kTemporarySuffix) {
        std::error_code ignored;
        fs::remove(it->path(), ignored);
      }
    }
  }
}

}  // namespace shadecheck
