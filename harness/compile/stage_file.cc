#include "harness/compile/stage_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <system_error>

namespace shadecheck {
namespace {

namespace fs = std::filesystem;

constexpr std::size_t kReadChunk = 1 << 16;  // bytes per read(2)
// The UTF-8 encoding of U+FEFF, which editors on Windows write at the start of a file.
constexpr std::string_view kUtf8ByteOrderMark = "\xEF\xBB\xBF";

// What kind of file `mode` is, for a message: "a FIFO (named pipe)", ...
std::string KindOf(mode_t mode) {
  if (S_ISDIR(mode)) return "a folder";
  if (S_ISFIFO(mode)) return "a FIFO (named pipe)";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

// Whether `path` is `folder` or lies under it (both canonical).
bool Inside(const fs::path& path, const fs::path& folder) {
  const auto [f, p] = std::mismatch(folder.begin(), folder.end(), path.begin(), path.end());
  return f == folder.end();
}

std::string TooLarge(std::uint64_t size) {
  return "the shader file has " + std::to_string(size) + " bytes, more than the " +
         std::to_string(kMaxShaderFileBytes) + " a shader file may have";
}

// Closes a file descriptor when it goes out of scope.
struct FdCloser {
  int fd;
  ~FdCloser() { ::close(fd); }
};

}  // namespace

Result<StageSource> ReadStage(const std::string& path) {
  const auto fail = [&path](const std::string& why) { return Fail(path + ": error: " + why); };
  const auto cannot_read = [&fail](const std::string& why) {
    return fail("cannot read the shader file: " + why);
  };
  const fs::path file(path);
  const fs::path folder = file.has_parent_path() ? file.parent_path() : fs::path(".");
  std::error_code error;
  const fs::path root = fs::canonical(folder, error);
  if (error) return cannot_read(error.message());
  const fs::path target = fs::canonical(file, error);
  if (error) return cannot_read(error.message());
  if (!Inside(target, root)) {
    return fail("the shader file is a symbolic link leading outside its folder " + folder.string() +
                " (to " + target.string() + ")");
  }
  // The kind is checked before opening: opening a FIFO for reading blocks, a device may act.
  struct stat status {};
  if (::stat(target.c_str(), &status) != 0) return cannot_read(std::strerror(errno));
  if (!S_ISREG(status.st_mode)) return fail("the shader file is " + KindOf(status.st_mode));
  if (static_cast<std::uint64_t>(status.st_size) > kMaxShaderFileBytes) {
    return fail(TooLarge(static_cast<std::uint64_t>(status.st_size)));
  }
  // O_NONBLOCK and O_NOFOLLOW in case it was replaced since (by a FIFO, or a link elsewhere).
  const int fd = ::open(target.c_str(), O_RDONLY | O_NONBLOCK | O_NOFOLLOW | O_CLOEXEC);
  if (fd < 0) return cannot_read(std::strerror(errno));
  const FdCloser closer{fd};
  if (::fstat(fd, &status) != 0) return cannot_read(std::strerror(errno));
  if (!S_ISREG(status.st_mode)) return fail("the shader file is " + KindOf(status.st_mode));
  std::string text;
  char buffer[kReadChunk];
  while (true) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return cannot_read(std::strerror(errno));
    if (n == 0) break;
    text.append(buffer, static_cast<std::size_t>(n));
    if (text.size() > kMaxShaderFileBytes) return fail(TooLarge(text.size()) + " (it grew)");
  }
  return StageSource{path, NormalizedSource(text)};
}

std::string NormalizedSource(std::string_view text) {
  if (text.starts_with(kUtf8ByteOrderMark)) text.remove_prefix(kUtf8ByteOrderMark.size());
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] != '\r') {
      out += text[i];
      continue;
    }
    out += '\n';
    if (i + 1 < text.size() && text[i + 1] == '\n') ++i;  // CR LF: one line end
  }
  return out;
}

}  // namespace shadecheck
