// Writing the files the tool replaces (reports, golden images, the gradebook) so that none is
// ever seen half written: each goes through a temporary file beside it (a name of its own, so two
// writers never share one), fsync and a rename; a set of files is renamed in only once every one of
// them is written, so a full disk leaves the previous set. The temporaries an interrupted write
// leaves are removed before the next run writes there.
#pragma once

#include <filesystem>
#include <span>
#include <string>
#include <string_view>

#include "core/result.h"

namespace shadecheck {

/// Writes `bytes` to `file` through a temporary `file`.XXXXXX.tmp, fsync and rename: `file` is
/// whole or as it was.
Result<void> WriteFileAtomically(const std::filesystem::path& file, std::string_view bytes);

/// One file of a set written together.
struct FileContents {
  std::filesystem::path file;
  std::string bytes;
};

/// Writes every file of `files` to its own temporary and syncs it; only when all are written
/// renames each over its target, in order (put the file readers check for last). If one cannot
/// be written, no file is renamed and the temporaries are removed: the set there before stays.
Result<void> WriteFileSetAtomically(std::span<const FileContents> files);

/// Removes the `*.tmp` files an interrupted write left directly in `dir`.
void RemoveStaleTemporaries(const std::filesystem::path& dir);

/// Creates `dir` and its parents if missing; an error `dir: cannot create folder: why`, also when
/// `dir` exists but is no folder.
Result<void> CreateFolder(const std::filesystem::path& dir);

}  // namespace shadecheck
