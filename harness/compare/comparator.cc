#include "harness/compare/comparator.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <tuple>
#include <utility>

#include <glm/gtc/type_ptr.hpp>

namespace shadecheck {
namespace {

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
  result.covered = result.compared;
  result.covered_over_tolerance = result.compared;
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

// Float ULP at `value`: the gap to the next float away from zero (the smallest normal ULP for 0).
// The next float of a finite non-negative float is the one whose bits are one higher (the largest
// float's is infinity), as std::nextafter gives, without its cost per channel.
double FloatUlp(double value) {
  const float f = std::abs(static_cast<float>(value));
  if (!std::isfinite(f)) return kInfinity;
  const float next = std::bit_cast<float>(std::bit_cast<std::uint32_t>(f) + 1u);
  return static_cast<double>(next - f);
}

// The median and the 99th percentile of `values` (reordered), 0 if empty. After the median's
// nth_element every later element is at least the median, so the percentile (a later rank) is
// searched among those only: the same values as two nth_elements over everything.
std::pair<double, double> MedianAndP99(std::vector<double>& values) {
  if (values.empty()) return {0.0, 0.0};
  const auto rank = [&values](double q) {
    return static_cast<std::ptrdiff_t>(q * static_cast<double>(values.size() - 1));
  };
  const auto median = values.begin() + rank(0.5);
  const auto p99 = values.begin() + rank(0.99);
  std::nth_element(values.begin(), median, values.end());
  const double median_value = *median;  // the second nth_element may move it
  std::nth_element(median, p99, values.end());
  return {median_value, *p99};
}

// Whether pixel (x, y) is one whose band width enters the statistics: all of them, unless the
// reference cleared bands cheaply; then the sample it computed whatever the check said.
bool InSample(const reference::ReferenceImage& image, int x, int y) {
  return image.band_sample <= 1 || (x % image.band_sample == 0 && y % image.band_sample == 0);
}

// The gate with bands for one compared pixel: its channels inside its band. Replaces the
// tolerance verdict (over_tolerance, non_finite, error_map) and gathers the band statistics.
class BandJudge {
 public:
  BandJudge(const reference::ReferenceImage& expected, const CompareConfig& config,
            CompareResult& result)
      : expected_(expected), config_(config), result_(result) {
    result.used_bands = true;
    result.worst.margin = kInfinity;
  }

  void Judge(std::size_t i, int x, int y, const float* pixel, const double* wanted) {
    const reference::PixelBand& band = expected_.bands[i];
    if (band.cleared) {
      // The GPU's own colour, proven inside (so finite, neither ambiguous nor undefined): no
      // width, no margin.
      ++result_.cleared;
      result_.error_map[i] = 0.0f;
      return;
    }
    if (band.ambiguous) ++result_.ambiguous;
    if (band.undefined) {
      ++result_.undefined;
      if (config_.strict) ++result_.over_tolerance;
      result_.error_map[i] = config_.strict ? std::numeric_limits<float>::infinity() : 0.0f;
      return;
    }
    // With cleared bands the statistics come from the sample of computed ones.
    const bool measured = InSample(expected_, x, y);
    // An ambiguous pixel's band is the union of its branch combinations' (PixelBand::branches):
    // it is judged by the one the GPU's colour fits best; its width is their hull's.
    const reference::PixelBand& judged = band.branches != 0 ? BestBranch(band, pixel) : band;
    if (!measured && band.branches == 0 && InsideEveryChannel(band, pixel, i, x, y, wanted)) {
      return;
    }
    double excess = 0.0;
    bool inside = true;
    for (int c = 0; c < kChannels; ++c) {
      const auto ch = static_cast<std::size_t>(c);
      const double lo = judged.lo[ch];
      const double hi = judged.hi[ch];
      const double value = pixel[c];
      const double reference = wanted[c];
      double margin;
      if (std::isnan(value)) {
        ++result_.non_finite;
        margin = judged.may_be_nan ? 0.0 : -kInfinity;
      } else {
        if (std::isinf(value)) ++result_.non_finite;
        margin = std::min(value - lo, hi - value);
      }
      if (margin < 0) {
        inside = false;
        excess = std::max(excess, -margin);
        ++result_.outside_by_channel[ch];
      }
      const double width = static_cast<double>(band.hi[ch]) - band.lo[ch];
      if (measured && std::isfinite(width)) {
        widths_.push_back(width);
        widths_ulps_.push_back(width / FloatUlp(reference));
      }
      if (margin < result_.worst.margin) {
        result_.worst = WorstPixel{x, y, c, reference, lo, hi, value, margin};
      }
    }
    if (!inside) ++result_.over_tolerance;
    result_.error_map[i] = static_cast<float>(excess);
  }

  // The usual computed band: every channel finite and inside, so no excess and no non-finite
  // count; only the worst margin to keep (the first channel reaching the pixel's smallest, as
  // the loop in Judge would). False, having changed nothing, otherwise.
  bool InsideEveryChannel(const reference::PixelBand& band, const float* pixel, std::size_t i,
                          int x, int y, const double* wanted) {
    std::array<double, kChannels> margin;
    for (std::size_t c = 0; c < kChannels; ++c) {
      const double value = pixel[c];
      margin[c] = std::min(value - band.lo[c], band.hi[c] - value);
    }
    // NaN (from a NaN value) and negative margins fail; infinite values give -inf or NaN.
    if (!(margin[0] >= 0 && margin[1] >= 0 && margin[2] >= 0 && margin[3] >= 0) ||
        !(std::abs(pixel[0]) + std::abs(pixel[1]) + std::abs(pixel[2]) + std::abs(pixel[3]) <=
          std::numeric_limits<float>::max())) {
      return false;
    }
    const double smallest =
        std::min(std::min(margin[0], margin[1]), std::min(margin[2], margin[3]));
    if (smallest < result_.worst.margin) {
      const int c = margin[0] == smallest   ? 0
                    : margin[1] == smallest ? 1
                    : margin[2] == smallest ? 2
                                            : 3;
      const auto ch = static_cast<std::size_t>(c);
      result_.worst = WorstPixel{x, y, c, wanted[c], band.lo[ch], band.hi[ch], pixel[c], smallest};
    }
    result_.error_map[i] = 0.0f;
    return true;
  }

  // The branch band of ambiguous `band` (with branches) whose smallest channel margin for the
  // GPU's colour `pixel` is the largest: the one holding it if any does, else the nearest.
  const reference::PixelBand& BestBranch(const reference::PixelBand& band, const float* pixel) {
    const std::vector<reference::BranchBand>& branches = reference::BranchBandsOf(expected_, band);
    const reference::PixelBand* best = &band;
    double best_margin = -kInfinity;
    for (const reference::BranchBand& branch : branches) {
      double smallest = kInfinity;
      for (std::size_t c = 0; c < kChannels; ++c) {
        const double value = pixel[c];
        const double margin = std::isnan(value)
                                  ? (branch.band.may_be_nan ? 0.0 : -kInfinity)
                                  : std::min(value - branch.band.lo[c], branch.band.hi[c] - value);
        smallest = std::min(smallest, margin);
      }
      if (best == &band || smallest > best_margin) {
        best = &branch.band;
        best_margin = smallest;
      }
    }
    return *best;
  }

  void Finish() {
    std::tie(result_.band_median, result_.band_p99) = MedianAndP99(widths_);
    std::tie(result_.band_median_ulps, result_.band_p99_ulps) = MedianAndP99(widths_ulps_);
    if (!std::isfinite(result_.worst.margin)) result_.worst = WorstPixel{};
    result_.abs_tolerance = 0.0;  // no tolerance: the heat-map shows the excess over the band
  }

 private:
  const reference::ReferenceImage& expected_;
  const CompareConfig& config_;
  CompareResult& result_;
  std::vector<double> widths_;
  std::vector<double> widths_ulps_;
};

}  // namespace

CompareResult Compare(const reference::ReferenceImage& expected, const std::vector<float>& actual,
                      const CompareConfig& config) {
  if (!SizesMatch(expected, actual) ||
      (config.pixel_mask != nullptr && config.pixel_mask->size() != PixelCount(expected))) {
    return SizeMismatch(expected, config);
  }
  CompareResult result;
  result.abs_tolerance = config.abs_tolerance;
  result.error_map.resize(PixelCount(expected));
  // With bands they judge each pixel (BandJudge), in the same pass as the error statistics.
  std::optional<BandJudge> bands;
  if (!expected.bands.empty() && expected.bands.size() == PixelCount(expected)) {
    bands.emplace(expected, config, result);
  }

  double sum_squares = 0.0;      // over pixels with finite errors
  std::int64_t rmse_pixels = 0;  // pixels in sum_squares
  for (int y = 0; y < expected.height; ++y) {
    for (int x = 0; x < expected.width; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * static_cast<std::size_t>(expected.width) +
                            static_cast<std::size_t>(x);
      const float* pixel = actual.data() + i * kChannels;
      const double* wanted = glm::value_ptr(expected.rgba[i]);  // glm's [] is a switch
      const bool actual_finite = AllFinite(pixel);
      if ((expected.coverage[i] == reference::Coverage::kUncertain && actual_finite) ||
          (config.pixel_mask != nullptr && (*config.pixel_mask)[i] == 0)) {
        ++result.excluded;
        result.error_map[i] = kExcludedError;
        continue;
      }
      ++result.compared;
      const bool covered = expected.coverage[i] != reference::Coverage::kEmpty;
      const std::int64_t over_before = result.over_tolerance;
      double pixel_error = 0.0;  // max over channels
      bool errors_finite = true;
      // The usual pixel, every error finite: the same as the loop below, without its branches.
      const double e0 = std::abs(static_cast<double>(pixel[0]) - wanted[0]);
      const double e1 = std::abs(static_cast<double>(pixel[1]) - wanted[1]);
      const double e2 = std::abs(static_cast<double>(pixel[2]) - wanted[2]);
      const double e3 = std::abs(static_cast<double>(pixel[3]) - wanted[3]);
      if (e0 + e1 + e2 + e3 <= std::numeric_limits<double>::max()) {  // false on inf and NaN
        pixel_error = std::max(std::max(e0, e1), std::max(e2, e3));
        if (pixel_error > result.max_abs_error) {  // the first channel reaching it, as below
          result.max_abs_error = pixel_error;
          result.max_x = x;
          result.max_y = y;
          result.max_channel = e0 == pixel_error   ? 0
                               : e1 == pixel_error ? 1
                               : e2 == pixel_error ? 2
                                                   : 3;
        }
        sum_squares += ((e0 * e0 + e1 * e1) + e2 * e2) + e3 * e3;
        ++rmse_pixels;
      } else {
        double pixel_squares = 0.0;
        for (int c = 0; c < kChannels; ++c) {
          double error = std::abs(static_cast<double>(pixel[c]) - wanted[c]);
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
        if (errors_finite) {
          sum_squares += pixel_squares;
          ++rmse_pixels;
        }
      }
      if (bands) {
        bands->Judge(i, x, y, pixel, wanted);
      } else {
        if (!actual_finite) ++result.non_finite;
        if (!errors_finite || pixel_error > config.abs_tolerance) ++result.over_tolerance;
        result.error_map[i] = static_cast<float>(pixel_error);
      }
      if (covered) {
        ++result.covered;
        result.covered_over_tolerance += result.over_tolerance - over_before;
      }
    }
  }

  if (rmse_pixels > 0) {
    result.rmse = std::sqrt(sum_squares / static_cast<double>(rmse_pixels * kChannels));
  }
  if (bands) bands->Finish();
  if (result.compared > 0) {
    result.fraction_over =
        static_cast<double>(result.over_tolerance) / static_cast<double>(result.compared);
  }
  result.passed = result.over_tolerance == 0;
  return result;
}

}  // namespace shadecheck
