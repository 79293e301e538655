// Golden images (docs/cases.md#golden-images): a shader's output recorded once by `run --record`
// and compared with later runs, for shaders no reference formula describes. Stored as OpenEXR,
// 32-bit float RGBA, lossless, top row first as image viewers show it.
#pragma once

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

/// Writes `image` to `path` through a temporary beside it, renamed into place only when whole.
Result<void> WriteGoldenImage(const std::filesystem::path& path, const GoldenImage& image);

/// Reads a golden image written by WriteGoldenImage; fails naming `path` when it is missing,
/// not an OpenEXR file, or lacks a 32-bit float R, G, B or A channel.
Result<GoldenImage> ReadGoldenImage(const std::filesystem::path& path);

/// The reference image of a golden case: `golden` as the expected colour of every pixel, each
/// covered, its band each channel's value widened by `tolerance` (abs + rel * |value|, rounded
/// outwards to float). Fails when the sizes differ from `spec`'s image.
Result<reference::ReferenceImage> GoldenReference(const CaseSpec& spec, const GoldenImage& golden);

/// The root mean square of (actual - golden) over every channel of every pixel.
double GoldenRmse(const GoldenImage& golden, const std::vector<float>& actual);

}  // namespace shadecheck
