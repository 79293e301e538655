#include "harness/io/atomic_file.h"

#include <fcntl.h>
#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstddef>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>
#include <system_error>

namespace shadecheck {
namespace {

namespace fs = std::filesystem;

constexpr std::string_view kTemporarySuffix = ".tmp";      // beside its target, renamed over it
constexpr std::string_view kTemporaryPattern = ".XXXXXX";  // mkstemps makes each name unique
constexpr mode_t kFileMode = 0644;

std::string SystemError(const fs::path& path, std::string_view what, int error_number) {
  return path.string() + ": " + std::string(what) + ": " +
         std::generic_category().message(error_number);
}

// A temporary written and synced, not yet renamed over its target.
struct Written {
  fs::path temporary;
  fs::path file;
};

// Writes `bytes` to a new temporary beside `file`, named `file`.XXXXXX.tmp by mkstemps so that no
// two writers share one, and syncs it. On failure nothing is left behind.
Result<Written> WriteTemporary(const fs::path& file, std::string_view bytes) {
  std::string name = file.string();
  name.append(kTemporaryPattern).append(kTemporarySuffix);
  const int fd = ::mkostemps(name.data(), static_cast<int>(kTemporarySuffix.size()), O_CLOEXEC);
  if (fd < 0) return Fail(SystemError(file, "cannot create a temporary file beside it", errno));
  const fs::path temporary = name;
  const auto fail = [&](std::string_view what, int error_number) -> Result<Written> {
    ::close(fd);
    ::unlink(temporary.c_str());
    return Fail(SystemError(file, what, error_number));
  };
  if (::fchmod(fd, kFileMode) != 0) return fail("cannot set the mode", errno);
  std::size_t written = 0;
  while (written < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + written, bytes.size() - written);
    if (n < 0 && errno == EINTR) {
      continue;
    }
    if (n < 0) return fail("cannot write", errno);
    written += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0) return fail("cannot sync", errno);
  if (::close(fd) != 0) {
    const int error_number = errno;
    ::unlink(temporary.c_str());
    return Fail(SystemError(file, "cannot close", error_number));
  }
  return Written{temporary, file};
}

void RemoveTemporaries(std::span<const Written> written) {
  for (const Written& each : written) ::unlink(each.temporary.c_str());
}

// Renames each of `written` over its target, in order; a rename needs no space. If one fails, the
// temporaries not renamed yet are removed.
Result<void> RenameAll(std::span<const Written> written) {
  for (std::size_t i = 0; i < written.size(); ++i) {
    if (::rename(written[i].temporary.c_str(), written[i].file.c_str()) != 0) {
      const int error_number = errno;
      RemoveTemporaries(written.subspan(i));
      return Fail(
          SystemError(written[i].file, "cannot rename the temporary file to it", error_number));
    }
  }
  return {};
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
  auto temporary = WriteTemporary(file, bytes);
  if (!temporary) return std::unexpected(temporary.error());
  return RenameAll(std::span(&*temporary, 1));
}

Result<void> WriteFileSetAtomically(std::span<const FileContents> files) {
  std::vector<Written> written;
  for (const FileContents& each : files) {
    auto temporary = WriteTemporary(each.file, each.bytes);
    if (!temporary) {
      RemoveTemporaries(written);
      return std::unexpected(temporary.error());
    }
    written.push_back(std::move(*temporary));
  }
  return RenameAll(written);  // every byte is on disk now
}

void RemoveStaleTemporaries(const fs::path& dir) {
  std::error_code error;
  for (fs::directory_iterator it(dir, error), end; !error && it != end; it.increment(error)) {
    if (it->path().extension() == kTemporarySuffix) {
      std::error_code ignored;
      fs::remove(it->path(), ignored);
    }
  }
}

}  // namespace shadecheck
