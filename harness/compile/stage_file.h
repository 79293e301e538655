// Reading a shader file that may come from a hostile submission: only a regular file inside the
// folder that holds it, never blocking, never more than a bounded size.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "core/result.h"

namespace shadecheck {

/// One stage's source and the path it came from (used in messages).
struct StageSource {
  std::string path;
  std::string text;
};

/// Largest shader file read, in bytes: far above any hand-written shader (a 10 MB one is graded
/// like any other, tests/e2e/grade_test.cc), while a file of hundreds of MB would keep the reading
/// and glslang's preprocessor busy before the case's timeout could help.
inline constexpr std::uint64_t kMaxShaderFileBytes = std::uint64_t{16} << 20;

/// Reads `path` into a StageSource as ReadFile reads a file (harness/io/file_reader.h): a regular
/// file inside its folder, never blocking, at most kMaxShaderFileBytes. The text is
/// NormalizedSource's. Fails `path: error: why`.
Result<StageSource> ReadStage(const std::string& path);

/// `text` as every reader of it counts lines: a UTF-8 byte-order mark at its start dropped, and
/// each CR LF pair and each lone CR made one LF (GLSL ends a line at either, and at both together
/// once), so that glslang, Mesa and the harness's own messages all name the physical line.
std::string NormalizedSource(std::string_view text);

}  // namespace shadecheck
