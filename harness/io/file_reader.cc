#include "harness/io/file_reader.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <system_error>

#include "core/file_kind.h"

namespace shadecheck {
namespace {

namespace fs = std::filesystem;

// Whether `path` is `folder` or lies under it (both canonical).
bool Inside(const fs::path& path, const fs::path& folder) {
  const auto [f, p] = std::mismatch(folder.begin(), folder.end(), path.begin(), path.end());
  return f == folder.end();
}

// Builds the messages of one read: `path: LABEL why`.
struct Refusal {
  const fs::path& path;
  const FileKind& kind;
  std::string_view label;

  std::unexpected<Error> operator()(const std::string& why) const {
    return Fail(path.string() + ": " + std::string(label) + why);
  }
  std::unexpected<Error> CannotRead(int error_number) const {
    return (*this)("cannot read " + std::string(kind.noun) + ": " + std::strerror(error_number));
  }
  std::unexpected<Error> NotRegular(mode_t mode) const {
    return (*this)(std::string(kind.noun) + " is " +
                   std::string(DescribeFileType(FileTypeOfMode(mode))) + ", not a regular file");
  }
  std::unexpected<Error> TooLarge(std::uint64_t size) const {
    return (*this)(std::string(kind.noun) + " is " + std::to_string(size) +
                   " bytes, over the limit of " + std::to_string(kind.max_bytes));
  }
};

// The resolved file `path` names, checked as CheckFile says.
Result<fs::path> Checked(const fs::path& path, const Refusal& refuse) {
  const fs::path folder = path.has_parent_path() ? path.parent_path() : fs::path(".");
  std::error_code error;
  const fs::path root = fs::canonical(folder, error);
  if (error) return refuse.CannotRead(error.value());
  const fs::path target = fs::canonical(path, error);
  if (error) return refuse.CannotRead(error.value());
  if (!Inside(target, root)) {
    return refuse(std::string(refuse.kind.noun) +
                  " is a symbolic link leading outside its folder " + folder.string() + " (to " +
                  target.string() + ")");
  }
  // The kind is checked before opening: opening a FIFO for reading blocks, a device may act.
  struct stat status {};
  if (::stat(target.c_str(), &status) != 0) return refuse.CannotRead(errno);
  if (!S_ISREG(status.st_mode)) return refuse.NotRegular(status.st_mode);
  if (static_cast<std::uint64_t>(status.st_size) > refuse.kind.max_bytes) {
    return refuse.TooLarge(static_cast<std::uint64_t>(status.st_size));
  }
  return target;
}

// Closes a file descriptor when it goes out of scope.
struct FdCloser {
  int fd;
  ~FdCloser() { ::close(fd); }
};

}  // namespace

Result<void> CheckFile(const fs::path& path, const FileKind& kind, std::string_view label) {
  auto target = Checked(path, Refusal{path, kind, label});
  if (!target) return std::unexpected(target.error());
  return {};
}

Result<std::string> ReadFile(const fs::path& path, const FileKind& kind, std::string_view label) {
  const Refusal refuse{path, kind, label};
  auto target = Checked(path, refuse);
  if (!target) return std::unexpected(target.error());
  // O_NONBLOCK and O_NOFOLLOW in case it was replaced since (by a FIFO, or a link elsewhere).
  const int fd = ::open(target->c_str(), O_RDONLY | O_NONBLOCK | O_NOFOLLOW | O_CLOEXEC);
  if (fd < 0) return refuse.CannotRead(errno);
  const FdCloser closer{fd};
  struct stat status {};
  if (::fstat(fd, &status) != 0) return refuse.CannotRead(errno);
  if (!S_ISREG(status.st_mode)) return refuse.NotRegular(status.st_mode);
  std::string text;
  char buffer[kReadChunk];
  while (true) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return refuse.CannotRead(errno);
    if (n == 0) break;
    text.append(buffer, static_cast<std::size_t>(n));
    if (text.size() > kind.max_bytes) {
      return refuse(std::string(kind.noun) + " grew past the limit of " +
                    std::to_string(kind.max_bytes) + " bytes while read");
    }
  }
  return text;
}

Result<fs::path> ResolveInside(const fs::path& folder, std::string_view relative) {
  const fs::path given(relative);
  const fs::path base = folder.empty() ? fs::path(".") : folder;
  const std::string quoted = "'" + std::string(relative) + "'";
  if (given.empty()) return Fail("an empty path");
  if (given.is_absolute()) {
    return Fail(quoted + " is an absolute path; it must be relative to the folder " +
                base.string());
  }
  const fs::path normal = given.lexically_normal();
  if (!normal.empty() && *normal.begin() == "..") {
    return Fail(quoted + " leads outside the folder " + base.string());
  }
  // A symbolic link on the way (a link to a folder elsewhere) may still lead out.
  std::error_code error;
  const fs::path root = fs::weakly_canonical(base, error);
  const fs::path target = error ? fs::path() : fs::weakly_canonical(base / given, error);
  if (error) {
    return Fail(quoted + ": cannot resolve it in " + base.string() + ": " + error.message());
  }
  if (!Inside(target, root)) {
    return Fail(quoted + " leads outside the folder " + base.string() + " (to " + target.string() +
                ")");
  }
  return folder / given;
}

}  // namespace shadecheck
