#include "harness/compare/comparator.h"

#include <cmath>
#include <cstdint>
#include <cstddef>
#include <limits>
#include <vector>

#include <glm/glm.hpp>
#include <gtest/gtest.h>

namespace shadecheck {
namespace {

using reference::Coverage;
using reference::ReferenceImage;

constexpr double kTolerance = 1.0 / 1024.0;  // exactly representable, far above float rounding
const glm::dvec4 kClearColor(0.0, 0.0, 0.0, 1.0);
const glm::dvec4 kGrey(0.5, 0.5, 0.5, 1.0);

// A width x height reference of one colour and coverage, built by hand (no rasteriser).
ReferenceImage Uniform(int width, int height, const glm::dvec4& color, Coverage coverage) {
  ReferenceImage image;
  image.width = width;
  image.height = height;
  const auto pixels = static_cast<std::size_t>(width * height);
  image.rgba.assign(pixels, color);
  image.coverage.assign(pixels, coverage);
  return image;
}

// The float image a perfect renderer would return for `image`.
std::vector<float> Pixels(const ReferenceImage& image) {
  std::vector<float> rgba;
  for (const glm::dvec4& color : image.rgba) {
    for (int c = 0; c < 4; ++c) {
      rgba.push_back(static_cast<float>(color[c]));
    }
  }
  return rgba;
}

float& Channel(std::vector<float>& rgba, const ReferenceImage& image, int x, int y, int c) {
  return rgba[static_cast<std::size_t>(((y * image.width) + x) * 4 + c)];
}

CompareConfig Config() { return CompareConfig{.abs_tolerance = kTolerance}; }

// `image` with a band of +-half_width around each pixel's colour.
ReferenceImage WithBands(ReferenceImage image, float half_width);

TEST(CompareTest, ExactMatch) {
  const ReferenceImage expected = Uniform(3, 2, kGrey, Coverage::kCovered);
  const CompareResult result = Compare(expected, Pixels(expected), Config());
  EXPECT_TRUE(result.passed);
  EXPECT_EQ(result.compared, 6);
  EXPECT_EQ(result.excluded, 0);
  EXPECT_EQ(result.over_tolerance, 0);
  EXPECT_EQ(result.non_finite, 0);
  EXPECT_EQ(result.fraction_over, 0.0);
  EXPECT_EQ(result.max_abs_error, 0.0);
  EXPECT_EQ(result.max_x, -1);
  EXPECT_EQ(result.max_channel, -1);
  EXPECT_EQ(result.rmse, 0.0);
  EXPECT_EQ(result.abs_tolerance, kTolerance);
  EXPECT_EQ(result.error_map, std::vector<float>(6, 0.0f));
}

TEST(CompareTest, WithinTolerancePasses) {
  const ReferenceImage expected = Uniform(2, 2, kGrey, Coverage::kCovered);
  std::vector<float> actual = Pixels(expected);
  Channel(actual, expected, 1, 1, 2) = static_cast<float>(0.5 + kTolerance);  // exactly at it
  const CompareResult result = Compare(expected, actual, Config());
  EXPECT_TRUE(result.passed);
  EXPECT_EQ(result.over_tolerance, 0);
  EXPECT_EQ(result.max_abs_error, kTolerance);
}

TEST(CompareTest, OverToleranceFails) {
  const ReferenceImage expected = Uniform(4, 3, kGrey, Coverage::kCovered);
  std::vector<float> actual = Pixels(expected);
  Channel(actual, expected, 0, 0, 0) = 0.5f + 0.01f;
  Channel(actual, expected, 2, 1, 1) = 0.5f - 0.25f;  // the largest error
  Channel(actual, expected, 3, 2, 3) = 1.0f - 0.125f;
  const CompareResult result = Compare(expected, actual, Config());
  EXPECT_FALSE(result.passed);
  EXPECT_EQ(result.compared, 12);
  EXPECT_EQ(result.over_tolerance, 3);
  EXPECT_DOUBLE_EQ(result.fraction_over, 3.0 / 12.0);
  EXPECT_EQ(result.max_abs_error, 0.25);
  EXPECT_EQ(result.max_x, 2);
  EXPECT_EQ(result.max_y, 1);
  EXPECT_EQ(result.max_channel, 1);
  EXPECT_EQ(result.error_map[static_cast<std::size_t>(1 * 4 + 2)], 0.25f);
}

TEST(CompareTest, NaNAlwaysFails) {
  const ReferenceImage expected = Uniform(2, 1, kGrey, Coverage::kCovered);
  std::vector<float> actual = Pixels(expected);
  Channel(actual, expected, 1, 0, 2) = std::numeric_limits<float>::quiet_NaN();
  const CompareResult result =
      Compare(expected, actual, CompareConfig{.abs_tolerance = std::numeric_limits<double>::max()});
  EXPECT_FALSE(result.passed);
  EXPECT_EQ(result.non_finite, 1);
  EXPECT_EQ(result.over_tolerance, 1);
  EXPECT_EQ(result.max_abs_error, std::numeric_limits<double>::infinity());
  EXPECT_EQ(result.max_x, 1);
  EXPECT_EQ(result.max_y, 0);
  EXPECT_EQ(result.max_channel, 2);
  EXPECT_EQ(result.error_map[1], std::numeric_limits<float>::infinity());
}

TEST(CompareTest, InfAlwaysFails) {
  const ReferenceImage expected = Uniform(2, 1, kGrey, Coverage::kCovered);
  std::vector<float> actual = Pixels(expected);
  Channel(actual, expected, 0, 0, 3) = -std::numeric_limits<float>::infinity();
  const CompareResult result = Compare(expected, actual, Config());
  EXPECT_FALSE(result.passed);
  EXPECT_EQ(result.non_finite, 1);
  EXPECT_EQ(result.over_tolerance, 1);
  EXPECT_EQ(result.max_abs_error, std::numeric_limits<double>::infinity());
  EXPECT_EQ(result.max_channel, 3);
}

TEST(CompareTest, NonFiniteFailsEvenWhereUncertain) {
  const ReferenceImage expected = Uniform(2, 1, kGrey, Coverage::kUncertain);
  std::vector<float> actual = Pixels(expected);
  Channel(actual, expected, 0, 0, 0) = std::numeric_limits<float>::quiet_NaN();
  const CompareResult result = Compare(expected, actual, Config());
  EXPECT_FALSE(result.passed);
  EXPECT_EQ(result.compared, 1);
  EXPECT_EQ(result.excluded, 1);
  EXPECT_EQ(result.non_finite, 1);
}

TEST(CompareTest, UncertainPixelsExcluded) {
  ReferenceImage expected = Uniform(3, 1, kGrey, Coverage::kCovered);
  expected.coverage[1] = Coverage::kUncertain;
  std::vector<float> actual = Pixels(expected);
  Channel(actual, expected, 1, 0, 0) = 0.0f;  // the edge pixel stayed clear
  const CompareResult result = Compare(expected, actual, Config());
  EXPECT_TRUE(result.passed);
  EXPECT_EQ(result.compared, 2);
  EXPECT_EQ(result.excluded, 1);
  EXPECT_EQ(result.max_abs_error, 0.0);
  EXPECT_TRUE(std::isnan(result.error_map[1]));
  EXPECT_EQ(result.error_map[0], 0.0f);
}

// A pixel mask (grade's feedback reruns) excludes every pixel off it, a NaN or a wrong colour
// included, and judges those on it as ever.
TEST(CompareTest, APixelMaskExcludesEveryPixelOffItWhateverItHolds) {
  const ReferenceImage expected = Uniform(4, 1, kGrey, Coverage::kCovered);
  std::vector<float> actual = Pixels(expected);
  Channel(actual, expected, 0, 0, 0) = std::numeric_limits<float>::quiet_NaN();
  Channel(actual, expected, 1, 0, 1) = 0.0f;
  Channel(actual, expected, 3, 0, 2) = 0.0f;
  const std::vector<std::uint8_t> mask = {0, 0, 1, 1};
  CompareConfig config = Config();
  config.pixel_mask = &mask;
  const CompareResult result = Compare(expected, actual, config);
  EXPECT_FALSE(result.passed);
  EXPECT_EQ(result.compared, 2);
  EXPECT_EQ(result.excluded, 2);
  EXPECT_EQ(result.over_tolerance, 1);  // (3, 0)
  EXPECT_EQ(result.non_finite, 0);
  EXPECT_TRUE(std::isnan(result.error_map[0]));
  EXPECT_TRUE(std::isnan(result.error_map[1]));
  EXPECT_EQ(result.max_x, 3);
  // A mask of another size is a size mismatch: everything fails.
  const std::vector<std::uint8_t> short_mask = {1, 1, 1};
  config.pixel_mask = &short_mask;
  EXPECT_EQ(Compare(expected, actual, config).over_tolerance, 4);
}

TEST(CompareTest, EmptyPixelsCompareAgainstClearColour) {
  const ReferenceImage expected = Uniform(2, 2, kClearColor, Coverage::kEmpty);
  std::vector<float> actual = Pixels(expected);
  Channel(actual, expected, 1, 0, 1) = 0.5f;  // something drawn where nothing should be
  const CompareResult result = Compare(expected, actual, Config());
  EXPECT_FALSE(result.passed);
  EXPECT_EQ(result.compared, 4);
  EXPECT_EQ(result.over_tolerance, 1);
  EXPECT_EQ(result.max_x, 1);
  EXPECT_EQ(result.max_y, 0);
}

// The covered pixels, and those of them wrong, are counted apart from the background: a share of
// right pixels over the covered ones does not count the cleared background as matched.
TEST(CompareTest, CoveredPixelsAreCountedApartFromTheBackground) {
  ReferenceImage expected = Uniform(3, 2, kClearColor, Coverage::kEmpty);
  expected.coverage[0] = Coverage::kCovered;
  expected.coverage[1] = Coverage::kCovered;
  expected.coverage[2] = Coverage::kUncertain;  // excluded: neither covered nor background
  std::vector<float> actual = Pixels(expected);
  Channel(actual, expected, 0, 0, 0) = 0.5f;  // a covered pixel wrong
  Channel(actual, expected, 1, 1, 2) = 0.5f;  // a background pixel wrong
  const CompareResult result = Compare(expected, actual, Config());
  EXPECT_EQ(result.compared, 5);
  EXPECT_EQ(result.over_tolerance, 2);
  EXPECT_EQ(result.covered, 2);
  EXPECT_EQ(result.covered_over_tolerance, 1);
  const CompareResult banded = Compare(WithBands(expected, 0.001f), actual);
  EXPECT_EQ(banded.covered, 2);
  EXPECT_EQ(banded.covered_over_tolerance, 1);
}

TEST(CompareTest, SizeMismatchFails) {
  const ReferenceImage expected = Uniform(3, 2, kGrey, Coverage::kCovered);
  std::vector<float> actual = Pixels(expected);
  actual.resize(actual.size() - 4);
  const CompareResult result = Compare(expected, actual, Config());
  EXPECT_FALSE(result.passed);
  EXPECT_EQ(result.compared, 6);
  EXPECT_EQ(result.over_tolerance, 6);
  EXPECT_EQ(result.fraction_over, 1.0);
  EXPECT_EQ(result.max_abs_error, std::numeric_limits<double>::infinity());
  EXPECT_EQ(result.error_map.size(), 6u);
}

TEST(CompareTest, RmseOfKnownDifference) {
  // Errors 0.5 (R of pixel 0) and 0.25 (B of pixel 1), the other six channels exact:
  // sqrt((0.5^2 + 0.25^2) / (2 pixels * 4 channels)) = sqrt(0.3125 / 8) = sqrt(0.0390625).
  const ReferenceImage expected = Uniform(2, 1, kGrey, Coverage::kCovered);
  std::vector<float> actual = Pixels(expected);
  Channel(actual, expected, 0, 0, 0) = 1.0f;
  Channel(actual, expected, 1, 0, 2) = 0.25f;
  const CompareResult result = Compare(expected, actual, Config());
  EXPECT_DOUBLE_EQ(result.rmse, 0.19764235376052372);
}

TEST(CompareTest, RmseLeavesOutNonFinitePixels) {
  const ReferenceImage expected = Uniform(2, 1, kGrey, Coverage::kCovered);
  std::vector<float> actual = Pixels(expected);
  Channel(actual, expected, 0, 0, 0) = 1.0f;  // error 0.5 in the one finite pixel
  Channel(actual, expected, 1, 0, 0) = std::numeric_limits<float>::infinity();
  const CompareResult result = Compare(expected, actual, Config());
  EXPECT_DOUBLE_EQ(result.rmse, 0.25);  // sqrt(0.25 / 4)
}

}  // namespace
}  // namespace shadecheck

namespace shadecheck {
namespace {

using reference::PixelBand;

// `image` with every pixel's band [value - half_width, value + half_width] per channel.
ReferenceImage WithBands(ReferenceImage image, float half_width) {
  for (const glm::dvec4& color : image.rgba) {
    PixelBand band;
    for (int c = 0; c < 4; ++c) {
      band.lo[static_cast<std::size_t>(c)] = static_cast<float>(color[c]) - half_width;
      band.hi[static_cast<std::size_t>(c)] = static_cast<float>(color[c]) + half_width;
    }
    image.bands.push_back(band);
  }
  return image;
}

ReferenceImage GreyWithBands(float half_width) {
  ReferenceImage image;
  image.width = 2;
  image.height = 2;
  image.rgba.assign(4, glm::dvec4(0.5, 0.5, 0.5, 1.0));
  image.coverage.assign(4, reference::Coverage::kCovered);
  return WithBands(image, half_width);
}

TEST(CompareBandsTest, InsideTheBandPasses) {
  const ReferenceImage expected = GreyWithBands(0.001f);
  std::vector<float> actual(16, 0.5f);
  for (std::size_t i = 3; i < 16; i += 4) actual[i] = 1.0f;
  actual[0] = 0.5009f;
  const CompareResult r = Compare(expected, actual);
  EXPECT_TRUE(r.passed);
  EXPECT_TRUE(r.used_bands);
  EXPECT_EQ(r.abs_tolerance, 0.0);
  EXPECT_NEAR(r.worst.margin, 0.0001, 1e-6);
  EXPECT_EQ(r.worst.x, 0);
  EXPECT_EQ(r.worst.channel, 0);
}

TEST(CompareBandsTest, JustOutsideTheBandFailsWhateverTheTolerance) {
  const ReferenceImage expected = GreyWithBands(0.0001f);
  std::vector<float> actual(16, 0.5f);
  for (std::size_t i = 3; i < 16; i += 4) actual[i] = 1.0f;
  actual[4] = 0.5002f;  // pixel 1, red: 1e-4 beyond a band far inside the old tolerance
  const CompareResult r = Compare(expected, actual, CompareConfig{1.0, false});
  EXPECT_FALSE(r.passed);
  EXPECT_EQ(r.over_tolerance, 1);
  EXPECT_LT(r.worst.margin, 0.0);
  EXPECT_EQ(r.worst.x, 1);
  EXPECT_GT(r.error_map[1], 0.0f);
  EXPECT_EQ(r.error_map[0], 0.0f);
}

TEST(CompareBandsTest, UndefinedPixelIsCountedAndPassesUnlessStrict) {
  ReferenceImage expected = GreyWithBands(0.0f);
  expected.bands[2].undefined = true;
  std::vector<float> actual(16, 0.5f);
  for (std::size_t i = 3; i < 16; i += 4) actual[i] = 1.0f;
  actual[8] = std::numeric_limits<float>::quiet_NaN();  // pixel 2: NaN, as llvmpipe may give
  const CompareResult lenient = Compare(expected, actual);
  EXPECT_TRUE(lenient.passed);
  EXPECT_EQ(lenient.undefined, 1);
  const CompareResult strict = Compare(expected, actual, CompareConfig{kAbsTolerance, true});
  EXPECT_FALSE(strict.passed);
  EXPECT_EQ(strict.over_tolerance, 1);
}

TEST(CompareBandsTest, NanFailsUnlessTheBandAdmitsIt) {
  ReferenceImage expected = GreyWithBands(0.1f);
  std::vector<float> actual(16, 0.5f);
  for (std::size_t i = 3; i < 16; i += 4) actual[i] = 1.0f;
  actual[0] = std::numeric_limits<float>::quiet_NaN();
  EXPECT_FALSE(Compare(expected, actual).passed);
  expected.bands[0].may_be_nan = true;
  EXPECT_TRUE(Compare(expected, actual).passed);
}

TEST(CompareBandsTest, AmbiguousPixelsAreCounted) {
  ReferenceImage expected = GreyWithBands(0.1f);
  expected.bands[3].ambiguous = true;
  std::vector<float> actual(16, 0.5f);
  for (std::size_t i = 3; i < 16; i += 4) actual[i] = 1.0f;
  const CompareResult r = Compare(expected, actual);
  EXPECT_TRUE(r.passed);
  EXPECT_EQ(r.ambiguous, 1);
}

TEST(CompareBandsTest, BandWidthStatistics) {
  // Every channel's band is 2 * 2^-10 wide: 2^-9, which is 2^-9 / ULP(0.5) = 2^-9 / 2^-24 ULPs
  // for the grey channels and 2^-9 / 2^-23 for alpha = 1.
  const ReferenceImage expected = GreyWithBands(1.0f / 1024.0f);
  std::vector<float> actual(16, 0.5f);
  for (std::size_t i = 3; i < 16; i += 4) actual[i] = 1.0f;
  const CompareResult r = Compare(expected, actual);
  EXPECT_DOUBLE_EQ(r.band_median, 1.0 / 512.0);
  EXPECT_DOUBLE_EQ(r.band_p99, 1.0 / 512.0);
  EXPECT_DOUBLE_EQ(r.band_median_ulps, 32768.0);
}

TEST(CompareBandsTest, MedianAndP99OfDistinctBandWidths) {
  // 100 pixels, channel widths k * 2^-20 for k = 1..400 in a scrambled order: over the 400
  // widths the median (rank 199) is 200 * 2^-20 and the 99th percentile (rank 395) 396 * 2^-20.
  ReferenceImage expected;
  expected.width = 10;
  expected.height = 10;
  expected.rgba.assign(100, glm::dvec4(0.5, 0.5, 0.5, 0.5));
  expected.coverage.assign(100, reference::Coverage::kCovered);
  for (int pixel = 0; pixel < 100; ++pixel) {
    PixelBand band;
    for (int c = 0; c < 4; ++c) {
      const int k = (pixel * 4 + c) * 37 % 400 + 1;  // 37 is prime to 400: a permutation
      band.lo[static_cast<std::size_t>(c)] = 0.5f;
      band.hi[static_cast<std::size_t>(c)] = 0.5f + static_cast<float>(k) * 0x1p-20f;
    }
    expected.bands.push_back(band);
  }
  const std::vector<float> actual(400, 0.5f);
  const CompareResult r = Compare(expected, actual);
  EXPECT_DOUBLE_EQ(r.band_median, 200 * 0x1p-20);
  EXPECT_DOUBLE_EQ(r.band_p99, 396 * 0x1p-20);
  EXPECT_DOUBLE_EQ(r.band_median_ulps, 200 * 0x1p-20 / 0x1p-24);
  EXPECT_DOUBLE_EQ(r.band_p99_ulps, 396 * 0x1p-20 / 0x1p-24);
}

TEST(CompareBandsTest, UncertainPixelsAreExcludedWithBandsToo) {
  ReferenceImage expected = GreyWithBands(0.0f);
  expected.coverage[1] = reference::Coverage::kUncertain;
  std::vector<float> actual(16, 0.5f);
  for (std::size_t i = 3; i < 16; i += 4) actual[i] = 1.0f;
  actual[4] = 0.9f;
  const CompareResult r = Compare(expected, actual);
  EXPECT_TRUE(r.passed);
  EXPECT_EQ(r.excluded, 1);
}

}  // namespace
}  // namespace shadecheck
