// Golden images (docs/cases.md#golden-images): a shader's output recorded once by `run --record`
// and compared with later runs, for shaders no reference formula describes. Stored as OpenEXR,
// 32-bit float RGBA, lossless, top row first as image viewers show it.
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

#include "core/result.h"
#include "harness/cases/case_file.h"
#include "reference/image.h"

namespace shadecheck {

/// An RGBA32F image, row 0 at the bottom as glReadPixels returns it.
struct GoldenImage {
  int width = 0;
  int height = 0;
  std::vector<float> rgba;  // width * height * 4
};

/// Largest golden image read, in bytes: the largest a case draws, 4096 x 4096 float RGBA, is
/// 256 MiB stored uncompressed; twice that leaves room for EXR's own tables.
inline constexpr std::uint64_t kMaxGoldenFileBytes = std::uint64_t{512} << 20;

/// Writes `image` to `path` (encoded whole in memory, then WriteFileAtomically): a write that
/// fails, on a full disk too, leaves the previous image and says why.
Result<void> WriteGoldenImage(const std::filesystem::path& path, const GoldenImage& image);

/// Reads a golden image written by WriteGoldenImage, which must be `width` x `height`; the file
/// is read as ReadFile reads (harness/io/file_reader.h), at most kMaxGoldenFileBytes. Fails naming
/// `path` when it is missing, no regular file, not an OpenEXR file, lacks a 32-bit float R, G, B
/// or A channel, or its header gives another size (checked before any pixel is read).
Result<GoldenImage> ReadGoldenImage(const std::filesystem::path& path, int width, int height);

/// The reference image of a golden case: `golden` as the expected colour of every pixel, each
/// covered, its band each channel's value widened by `tolerance` (abs + rel * |value|, rounded
/// outwards to float). Fails when the sizes differ from `spec`'s image.
Result<reference::ReferenceImage> GoldenReference(const CaseSpec& spec, const GoldenImage& golden);

/// The root mean square of (actual - golden) over every channel of every pixel.
double GoldenRmse(const GoldenImage& golden, const std::vector<float>& actual);

}  // namespace shadecheck
