#include "harness/compile/stage_file.h"

#include "harness/io/file_reader.h"

namespace shadecheck {
namespace {

// The UTF-8 encoding of U+FEFF, which editors on Windows write at the start of a file.
constexpr std::string_view kUtf8ByteOrderMark = "\xEF\xBB\xBF";

constexpr FileKind kShaderFile{"the shader file", kMaxShaderFileBytes};

}  // namespace

Result<StageSource> ReadStage(const std::string& path) {
  auto text = ReadFile(path, kShaderFile, "error: ");
  if (!text) return std::unexpected(text.error());
  return StageSource{path, NormalizedSource(*text)};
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
