#include "harness/compare/comparator.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

namespace shadecheck {
namespace {

constexpr int kChannels = 4;  // RGBA
constexpr double kInfinity = std::numeric_limits<double>::infinity();
constexpr float kExcludedError = std::numeric_limits<float>::quiet_NaN();

std::size_t PixelCount(const reference::ReferenceImage& image) {
  return static_cast<std::size_t>(std::max(image.width, 0)) *
         static_cast<std::size_t>(std::max(image.height, 0));
}

bool SizesMatch(const reference::ReferenceImage& expected, const std::vector<float>& actual) {
  const std::size_t pixels = PixelCount(expected);
  return expected.width >= 0 && expected.height >= 0 && expected.rgba.size() == pixels &&
         expected.coverage.size() == pixels && actual.size() == pixels * kChannels;
}

CompareResult SizeMismatch(const reference::ReferenceImage& expected, const CompareConfig& config) {
  const std::size_t pixels = PixelCount(expected);
  CompareResult result;
  result.passed = false;
  result.compared = static_cast<std::int64_t>(pixels);
  result.over_tolerance = result.compared;
  result.fraction_over = 1.0;
  result.max_abs_error = kInfinity;
  result.rmse = kInfinity;
  result.abs_tolerance = config.abs_tolerance;
  result.error_map.assign(pixels, std::numeric_limits<float>::infinity());
  return result;
}

bool AllFinite(const float* rgba) {
  return std::all_of(rgba, rgba + kChannels, [](float v) { return std::isfinite(v); });
}

}  // namespace

CompareResult Compare(const reference::ReferenceImage& expected, const std::vector<float>& actual,
                      const CompareConfig& config) {
  if (!SizesMatch(expected, actual)) {
    return SizeMismatch(expected, config);
  }
  CompareResult result;
  result.abs_tolerance = config.abs_tolerance;
  result.error_map.resize(PixelCount(expected));

  double sum_squares = 0.0;      // over pixels with finite errors
  std::int64_t rmse_pixels = 0;  // pixels in sum_squares
  for (int y = 0; y < expected.height; ++y) {
    for (int x = 0; x < expected.width; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * static_cast<std::size_t>(expected.width) +
                            static_cast<std::size_t>(x);
      const float* pixel = actual.data() + i * kChannels;
      const bool actual_finite = AllFinite(pixel);
      if (expected.coverage[i] == reference::Coverage::kUncertain && actual_finite) {
        ++result.excluded;
        result.error_map[i] = kExcludedError;
        continue;
      }
      ++result.compared;
      if (!actual_finite) {
        ++result.non_finite;
      }

      double pixel_error = 0.0;  // max over channels
      double pixel_squares = 0.0;
      bool errors_finite = true;
      for (int c = 0; c < kChannels; ++c) {
        double error = std::abs(static_cast<double>(pixel[c]) - expected.rgba[i][c]);
        if (!std::isfinite(error)) {
          error = kInfinity;
          errors_finite = false;
        }
        pixel_squares += error * error;
        pixel_error = std::max(pixel_error, error);
        if (error > result.max_abs_error) {
          result.max_abs_error = error;
          result.max_x = x;
          result.max_y = y;
          result.max_channel = c;
        }
      }
      if (!errors_finite || pixel_error > config.abs_tolerance) {
        ++result.over_tolerance;
      }
      if (errors_finite) {
        sum_squares += pixel_squares;
        ++rmse_pixels;
      }
      result.error_map[i] = static_cast<float>(pixel_error);
    }
  }

  if (rmse_pixels > 0) {
    result.rmse = std::sqrt(sum_squares / static_cast<double>(rmse_pixels * kChannels));
  }
  if (result.compared > 0) {
    result.fraction_over =
        static_cast<double>(result.over_tolerance) / static_cast<double>(result.compared);
  }
  result.passed = result.over_tolerance == 0;
  return result;
}

}  // namespace shadecheck
