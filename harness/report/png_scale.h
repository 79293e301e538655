// Smaller copies of report images, for a platform that limits the size of what it is sent
// (docs/platforms.md, "Images").
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "core/result.h"

namespace shadecheck {

/// A PNG file's bytes and its size in pixels.
struct ScaledPng {
  std::string png;
  int width = 0;   // pixels
  int height = 0;  // pixels
};

/// 8-bit RGBA pixels, `width` x `height`, top row first, encoded as a PNG file's bytes: fast
/// (PNG_IMAGE_FLAG_FAST) for images a report writes, else libpng's default compression, smaller.
/// Fails with libpng's message.
Result<std::string> EncodePng(int width, int height, const std::uint8_t* rgba, bool fast);

/// The width and height of the PNG `png` from its header, in a ScaledPng without bytes; fails when
/// it is no PNG.
Result<ScaledPng> PngSize(std::string_view png);

/// `png` (a PNG file's bytes, any format libpng reads) shrunk `factor` times in each direction by a
/// box filter: each pixel of the result is the mean of the up to factor x factor pixels it covers
/// (fewer at the right and bottom edges; the result is ceil(w / factor) x ceil(h / factor)), its
/// colour weighted by alpha; as an 8-bit RGBA PNG. `factor` 1 re-encodes. Fails when `png` does
/// not decode or `factor` is below 1.
Result<ScaledPng> DownscalePng(std::string_view png, int factor);

}  // namespace shadecheck
