// PNG files of pseudo-random pixels, which no compression shrinks: report images of a known size
// for the tests of what platforms are sent.
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

#include <gtest/gtest.h>

#include "harness/report/report_images.h"  // WritePng

namespace shadecheck {

/// Writes a `width` x `height` opaque PNG of noise drawn from `seed` to `file`, making its folder.
inline void WriteNoisePng(const std::filesystem::path& file, int width, int height,
                          std::uint32_t seed) {
  std::filesystem::create_directories(file.parent_path());
  std::vector<float> rgba(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4);
  std::uint32_t state = seed * 2654435761u + 1u;
  for (std::size_t i = 0; i < rgba.size(); ++i) {
    state = state * 1664525u + 1013904223u;  // Numerical Recipes' LCG
    rgba[i] = i % 4 == 3 ? 1.0f : static_cast<float>(state >> 24) / 255.0f;
  }
  ASSERT_TRUE(WritePng(file, width, height, rgba));
}

}  // namespace shadecheck
