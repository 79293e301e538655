// Where a shadecheck process finds its files: the folder of its own executable, the lecture suite
// it was built or installed with, and what a relative path means once the working folder is gone.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/result.h"

namespace shadecheck {

/// Where an installed shadecheck keeps the lecture suite, relative to ExecutableDir()
/// (`cmake --install` puts it there: PREFIX/bin/shadecheck, PREFIX/share/shadecheck/).
inline constexpr const char* kInstalledDataDir = "../share/shadecheck";

/// The folder holding the running executable (build/, or PREFIX/bin when installed); the working
/// folder if /proc/self/exe cannot be resolved.
std::filesystem::path ExecutableDir();

/// Whether the running executable lies in the build tree's top folder (build/shadecheck), which
/// reads the lecture suite from the source tree; any other, installed or copied, reads its own.
bool IsBuildTreeBinary();

/// The folder of the lecture suite (shaders/ with their binding files, cases/ with the rubric):
/// the source tree for the build tree's binary, else ExecutableDir()/kInstalledDataDir, which must
/// hold shaders/ and cases/ (an installed binary never falls back to the tree it was built from).
/// The folder is given relative to the working directory, so messages read `cases/x.toml:3:1:
/// ...` when run from the project root; an installed suite too, unless it lies outside the working
/// directory (then /usr/share/shadecheck/cases/x.toml, not ../../usr). Without a working folder
/// (deleted under the process) it is given absolute.
Result<std::filesystem::path> ProjectDir();

/// When the working folder is gone (deleted under the process), the error of the first of `paths`
/// that is relative and so names nothing, in one line; nullopt when there is none or the folder
/// is there. Absolute paths need no working folder.
std::optional<std::string> RelativePathWithoutWorkingFolder(const std::vector<std::string>& paths);

}  // namespace shadecheck
