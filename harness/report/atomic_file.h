// Writing a report folder's files so that none is ever seen half written: each goes through a
// temporary file beside it, fsync and a rename; the temporaries an interrupted write leaves are
// removed before the next run writes there.
#pragma once

#include <filesystem>
#include <string_view>

#include "core/result.h"

namespace shadecheck {

/// Writes `bytes` to `file` through `file`.tmp, fsync and rename: `file` is whole or absent.
Result<void> WriteFileAtomically(const std::filesystem::path& file, std::string_view bytes);

/// Removes the `*.tmp` files an interrupted write left in `dir` and `dir`/images.
void RemoveStaleTemporaries(const std::filesystem::path& dir);

/// Creates `dir` and its parents if missing; an error `dir: cannot create folder: why`, also when
/// `dir` exists but is no folder.
Result<void> CreateFolder(const std::filesystem::path& dir);

}  // namespace shadecheck
