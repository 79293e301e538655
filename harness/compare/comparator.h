// Pixel-by-pixel comparison of a rendered float image against the reference image.
#pragma once

#include <array>
#include <cstdint>
#include <string_view>
#include <vector>

#include "reference/image.h"

namespace shadecheck {

/// Accepted |actual - expected| per channel for images without bands (an image with bands is
/// judged by each pixel's band instead): 2^-13, 32x float's unit roundoff at 1.0 and
/// 1/32 of an 8-bit step, room for the few ULPs each op of a lighting formula may lose.
inline constexpr double kAbsTolerance = 1.0 / 8192.0;

/// Channels per pixel of every image compared and written: R, G, B, A.
inline constexpr int kChannels = 4;

/// A channel's name in reports and on the console, "r", "g", "b", "a"; "-" for another index.
constexpr std::string_view ChannelName(int channel) {
  constexpr std::string_view kNames[kChannels] = {"r", "g", "b", "a"};
  return channel >= 0 && channel < kChannels ? kNames[channel] : "-";
}

/// What to accept.
struct CompareConfig {
  double abs_tolerance = kAbsTolerance;  // only for images without bands
  bool strict = false;  // with bands: pixels whose value GLSL leaves undefined fail (a lint)
  // Non-null: width * height flags; only the pixels flagged non-zero are compared, the others
  // excluded whatever their colour (reference::DrawState::pixel_mask's runs).
  const std::vector<std::uint8_t>* pixel_mask = nullptr;
};

/// The pixel closest to (or furthest beyond) the edge of its band.
struct WorstPixel {
  int x = -1;
  int y = -1;
  int channel = -1;
  double expected = 0.0;  // the reference's double value
  double lo = 0.0;        // the band
  double hi = 0.0;
  double actual = 0.0;
  double margin = 0.0;  // distance from actual to the nearer band edge; negative outside
};

/// Result of comparing one image; pixel coordinates have row 0 at the bottom.
/// Invariants: compared + excluded = width * height, non_finite <= over_tolerance <= compared,
/// covered_over_tolerance <= covered <= compared, covered_over_tolerance <= over_tolerance.
struct CompareResult {
  bool passed = false;              // over_tolerance == 0 (and the sizes matched)
  std::int64_t compared = 0;        // pixels compared (not excluded)
  std::int64_t excluded = 0;        // pixels within rasterisation uncertainty of an edge
  std::int64_t over_tolerance = 0;  // compared pixels with some channel over tolerance
  std::int64_t non_finite = 0;      // pixels with a NaN or Inf channel (always failures)
  // Compared pixels some triangle covers (not kEmpty: the background is the clear colour's),
  // and those of them over tolerance. Not written to report.json.
  std::int64_t covered = 0;
  std::int64_t covered_over_tolerance = 0;
  double fraction_over = 0.0;       // over_tolerance / compared, 0 if nothing was compared
  double max_abs_error = 0.0;       // over compared pixels and channels; +inf if non-finite
  int max_x = -1;                   // pixel of max_abs_error; -1 if none above 0 or size mismatch
  int max_y = -1;
  int max_channel = -1;  // 0..3 = R, G, B, A; -1 if no error above 0
  double rmse = 0.0;     // over compared pixels with finite errors, all four channels
  double abs_tolerance = kAbsTolerance;  // the CompareConfig::abs_tolerance used
  std::vector<float> error_map;          // width * height: max channel error, NaN where excluded;
                                         // with bands, how far outside its band (0 inside)
  // With bands (ReferenceImage::bands) the gate is: every compared pixel inside its band.
  bool used_bands = false;
  std::int64_t ambiguous = 0;  // compared pixels where a comparison could go either way
  std::int64_t undefined = 0;  // compared pixels whose value GLSL leaves undefined
  std::int64_t cleared = 0;    // compared pixels the reference's cheap check cleared (no band)
  // The band statistics are over defined pixels' channels; where the reference cleared pixels
  // cheaply (ReferenceImage::band_sample), over its sample of computed bands.
  double band_median = 0.0;  // band width, framebuffer units
  double band_p99 = 0.0;
  double band_median_ulps = 0.0;  // the same in float ULPs of the reference value
  double band_p99_ulps = 0.0;
  WorstPixel worst;  // the smallest margin among defined pixels whose band was computed
  // With bands: per channel, the compared pixels outside their band in it (an ambiguous pixel
  // judged by the branch it fits best). Not written to report.json.
  std::array<std::int64_t, kChannels> outside_by_channel{};
};

/// Compares `actual` (width * height * 4 floats, RGBA, row 0 at the bottom) with `expected`.
/// Each channel's error is |actual - expected|; a pixel is over tolerance if some channel's error
/// exceeds config.abs_tolerance. kEmpty pixels are compared against the clear colour `expected`
/// holds; kUncertain pixels are excluded (NaN in error_map). A NaN or Inf actual channel fails its
/// pixel even where kUncertain: the error is +inf (max_abs_error, error_map), the pixel counts in
/// non_finite and over_tolerance, and is left out of rmse so that rmse stays finite. The first
/// pixel in scan order (rows from the bottom, left to right) with the largest error is max_x/y.
/// A size mismatch (actual.size() != width * height * 4, or `expected` inconsistent) fails: every
/// pixel compared, covered and over tolerance, fraction_over 1, max_abs_error and rmse +inf,
/// error_map +inf.
CompareResult Compare(const reference::ReferenceImage& expected, const std::vector<float>& actual,
                      const CompareConfig& config = {});

}  // namespace shadecheck
