// What the harness says about a file it is given: the kind of file a path is, in the words every
// message uses, and the size of one read(2).
#pragma once

#include <sys/types.h>

#include <cstddef>
#include <filesystem>
#include <string_view>

namespace shadecheck {

/// Bytes one read(2) of a file or a pipe asks for.
inline constexpr std::size_t kReadChunk = 1 << 16;

/// The kind of file `type` is, for a message: "a regular file", "a folder", "a FIFO (named
/// pipe)", "a character device", "a block device", "a socket", "a symbolic link", and "an
/// unknown kind of file" for any other.
std::string_view DescribeFileType(std::filesystem::file_type type);

/// The file type of a stat(2) `mode` (st_mode).
std::filesystem::file_type FileTypeOfMode(mode_t mode);

}  // namespace shadecheck
