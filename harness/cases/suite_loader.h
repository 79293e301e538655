// Loading what every subcommand starts from: the suite folders (the lecture's, or --suite ones)
// with their binding files and cases, and the shader source folders.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "core/result.h"
#include "harness/cases/suite.h"

namespace shadecheck {

/// The folder of the lecture suite (shaders/ and cases/), asked for only when a choice names no
/// suite folder; its error is the load's.
using LectureFolder = std::function<Result<std::filesystem::path>()>;

/// Loads the suite `choice` names (docs/using.md#a-suite-of-ones-own): each suite folder's
/// binding files (shaders/*.toml) and cases (cases/, or choice.cases for the one suite), the
/// lecture suite at `lecture_folder` when it names none. A suite whose case ids or shader names
/// another suite also has keeps its folder's name in front of them ("NAME/"), and so do the
/// patterns of its expectations file, which is loaded, checked against its cases and its
/// expected failures applied. `shaders`: the folders stage sources are read from, the first that
/// has a file (none: each binding's own folder). An error's message is what the CLI prints as it
/// is.
Result<Suite> LoadSuite(const SuiteChoice& choice, const std::vector<std::string>& shaders,
                        const LectureFolder& lecture_folder);

}  // namespace shadecheck
