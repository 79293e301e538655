// Reading a file the tool is given or finds named in another file, each of which may be hostile:
// only a regular file inside its folder, never blocking, never more than its kind's size limit
// (docs/using.md#files-shadecheck-reads). Every reader of the harness goes through here.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

#include "core/result.h"

namespace shadecheck {

/// A kind of file read: how messages name it and how large it may be.
struct FileKind {
  std::string_view noun;    // "the shader file", "the report", for messages
  std::uint64_t max_bytes;  // larger files are refused unread
};

/// Reads `path` whole. It must be a regular file inside its folder (the path's parent,
/// resolved): a symbolic link may lead elsewhere in that folder, not out of it. A FIFO, a device,
/// a socket or a folder is refused without being opened for reading, so nothing blocks; a file
/// over `kind.max_bytes` is refused unread, and one that grows past it while read is refused too.
/// Fails `path: LABEL why`, `label` being "" or "error: ".
Result<std::string> ReadFile(const std::filesystem::path& path, const FileKind& kind,
                             std::string_view label = "");

/// What ReadFile would refuse `path` for before reading it (missing, no regular file, a link out
/// of its folder, too large), checked without opening it; the message reads as ReadFile's.
Result<void> CheckFile(const std::filesystem::path& path, const FileKind& kind,
                       std::string_view label = "");

/// `relative`, a path read from a file, as a path inside `folder`: refused when it is absolute or
/// when it leads out of `folder`, by `..` or by a symbolic link on the way. The message says what
/// is wrong (`'../x' leads outside the folder F`), for the caller to put after its position.
Result<std::filesystem::path> ResolveInside(const std::filesystem::path& folder,
                                            std::string_view relative);

}  // namespace shadecheck
