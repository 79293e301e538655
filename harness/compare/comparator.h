// Pixel-by-pixel comparison of a rendered float image against the reference image.
#pragma once

#include <cstdint>
#include <vector>

#include "reference/rasterizer.h"

namespace shadecheck {

/// Accepted |actual - expected| per channel. Until the error-bound model (issue 4) replaces it,
/// this is the one tolerance: 2^-13, 32x float's unit roundoff at 1.0 and 1/32 of an 8-bit step,
/// room for the few ULPs each op of a lighting formula may lose, amplified by pow's exponent.
inline constexpr double kAbsTolerance = 1.0 / 8192.0;

/// What to accept.
struct CompareConfig {
  double abs_tolerance = kAbsTolerance;
};

/// Result of comparing one image; pixel coordinates have row 0 at the bottom.
struct CompareResult {
  bool passed = false;
  std::int64_t compared = 0;        // pixels compared (not excluded)
  std::int64_t excluded = 0;        // pixels within rasterisation uncertainty of an edge
  std::int64_t over_tolerance = 0;  // compared pixels with some channel over tolerance
  std::int64_t non_finite = 0;      // pixels with a NaN or Inf channel (always failures)
  double fraction_over = 0.0;       // over_tolerance / compared
  double max_abs_error = 0.0;       // over compared pixels and channels
  int max_x = -1;                   // pixel of max_abs_error
  int max_y = -1;
  int max_channel = -1;  // 0..3 = R, G, B, A
  double rmse = 0.0;     // over compared pixels and all four channels
  std::vector<float> error_map;  // width * height: max channel error, NaN where excluded
};

/// Compares `actual` (width * height * 4 floats, RGBA, row 0 at the bottom) with `expected`.
/// A size mismatch fails every pixel.
CompareResult Compare(const reference::ReferenceImage& expected, const std::vector<float>& actual,
                      const CompareConfig& config = {});

}  // namespace shadecheck
