// The reference image's helpers: whether a colour lies in a pixel's band (branches included),
// the band sample grid's step, and the cleared image.
#include "reference/image.h"

#include <cmath>
#include <limits>

#include <glm/glm.hpp>
#include <gtest/gtest.h>

namespace shadecheck::reference {
namespace {

// A band of [lo, hi] in every channel.
PixelBand BandOf(float lo, float hi) {
  PixelBand band;
  band.lo = {lo, lo, lo, lo};
  band.hi = {hi, hi, hi, hi};
  return band;
}

TEST(BandHolds, EveryChannelMustLieInTheBand) {
  const ReferenceImage image;
  const PixelBand band = BandOf(0.25f, 0.5f);
  const float inside[4] = {0.25f, 0.3f, 0.5f, 0.4f};
  const float outside[4] = {0.25f, 0.3f, 0.51f, 0.4f};
  EXPECT_TRUE(BandHolds(image, band, inside));
  EXPECT_FALSE(BandHolds(image, band, outside));
}

TEST(BandHolds, NanOnlyWhereItMayBeAndAnythingWhereUndefined) {
  const ReferenceImage image;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float rgba[4] = {nan, 0.3f, 0.3f, 0.3f};
  PixelBand band = BandOf(0.0f, 1.0f);
  EXPECT_FALSE(BandHolds(image, band, rgba));
  band.may_be_nan = true;
  EXPECT_TRUE(BandHolds(image, band, rgba));
  PixelBand undefined = BandOf(0.0f, 0.0f);
  undefined.undefined = true;
  const float far[4] = {7.0f, -7.0f, 7.0f, 7.0f};
  EXPECT_TRUE(BandHolds(image, undefined, far));
}

TEST(BandHolds, WithBranchesEveryChannelMustLieInOneSameBranch) {
  ReferenceImage image;
  BranchBand low{{}, BandOf(0.0f, 0.25f)};
  BranchBand high{{}, BandOf(0.75f, 1.0f)};
  image.branch_bands.push_back({low, high});
  PixelBand band = BandOf(0.0f, 1.0f);  // the hull
  band.ambiguous = true;
  band.branches = 1;
  const float all_low[4] = {0.1f, 0.1f, 0.1f, 0.1f};
  const float mixed[4] = {0.1f, 0.9f, 0.1f, 0.1f};  // in the hull, in no one branch
  const float between[4] = {0.5f, 0.5f, 0.5f, 0.5f};
  EXPECT_TRUE(BandHolds(image, band, all_low));
  EXPECT_FALSE(BandHolds(image, band, mixed));
  EXPECT_FALSE(BandHolds(image, band, between));
}

TEST(BranchBandsOf, IsEmptyWithoutBranchesOrForAnIndexOutOfRange) {
  ReferenceImage image;
  image.branch_bands.push_back({BranchBand{}, BranchBand{}});
  PixelBand band;
  EXPECT_TRUE(BranchBandsOf(image, band).empty());
  band.branches = 1;
  EXPECT_EQ(BranchBandsOf(image, band).size(), 2U);
  band.branches = 2;
  EXPECT_TRUE(BranchBandsOf(image, band).empty());
}

TEST(BandSampleFor, LeavesAtLeastTheSamplePixelsOnTheGrid) {
  EXPECT_EQ(BandSampleFor(32, 32), 1);  // below kBandSamplePixels: every pixel
  EXPECT_EQ(BandSampleFor(0, 0), 1);
  for (const int size : {64, 256, 1000, 4096}) {
    const int step = BandSampleFor(size, size);
    const int per_row = (size + step - 1) / step;
    EXPECT_GE(per_row * per_row, kBandSamplePixels) << size;
  }
  EXPECT_EQ(BandSampleFor(256, 256), 8);
}

TEST(ClearedImage, IsEmptyEverywhereWithTheClearColourAndAClampedDepth) {
  const ReferenceImage image = ClearedImage(3, 2, glm::dvec4(0.5, 0.25, 0.0, 1.0), 1.5);
  EXPECT_EQ(image.width, 3);
  EXPECT_EQ(image.height, 2);
  ASSERT_EQ(image.rgba.size(), 6U);
  for (std::size_t i = 0; i < image.rgba.size(); ++i) {
    EXPECT_EQ(image.rgba[i], glm::dvec4(0.5, 0.25, 0.0, 1.0));
    EXPECT_EQ(image.coverage[i], Coverage::kEmpty);
    EXPECT_EQ(image.depth[i], 1.0);
  }
  EXPECT_TRUE(ClearedImage(3, 2, glm::dvec4(0.0), std::nullopt).depth.empty());
  EXPECT_TRUE(ClearedImage(-1, 2, glm::dvec4(0.0), std::nullopt).rgba.empty());
}

}  // namespace
}  // namespace shadecheck::reference
