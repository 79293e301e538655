// A folder of one's own under the system's temporary folder, for files a tool writes only to read
// them back (a mutant's stages, compiled from files as any program is).
#pragma once

#include <filesystem>
#include <string_view>
#include <system_error>

#include "core/result.h"

namespace shadecheck {

/// A fresh, empty folder `TMP/PREFIX-PID-N`, removed with everything in it when the object goes.
class ScratchFolder {
 public:
  explicit ScratchFolder(std::string_view prefix);
  ~ScratchFolder();
  ScratchFolder(const ScratchFolder&) = delete;
  ScratchFolder& operator=(const ScratchFolder&) = delete;

  /// The folder; fails `cannot make a scratch folder: why` when it could not be made.
  Result<std::filesystem::path> root() const;

 private:
  std::error_code error_;
  std::filesystem::path root_;
};

/// Writes `text` to `file` (its folder created if missing), replacing it; fails `file: cannot
/// write what`.
Result<void> WriteScratchFile(const std::filesystem::path& file, std::string_view text,
                              std::string_view what);

}  // namespace shadecheck
