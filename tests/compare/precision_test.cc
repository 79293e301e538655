#include "harness/compare/precision.h"

#include <gtest/gtest.h>

namespace shadecheck {
namespace {

using reference::Coverage;

reference::ReferenceImage Image(int pixels) {
  reference::ReferenceImage image = reference::ClearedImage(pixels, 1, glm::dvec4(0.0));
  for (auto& c : image.coverage) c = Coverage::kCovered;
  return image;
}

TEST(Precision, Unorm8RoundsAndClampsTheValue) {
  reference::ReferenceImage image = Image(1);
  image.rgba[0] = {0.3, 1.5, -0.2, 100.4 / 255.0};
  QuantizeToUnorm8(image);
  EXPECT_DOUBLE_EQ(image.rgba[0].r, 77.0 / 255.0);  // 76.5 rounds up
  EXPECT_DOUBLE_EQ(image.rgba[0].g, 1.0);
  EXPECT_DOUBLE_EQ(image.rgba[0].b, 0.0);
  EXPECT_DOUBLE_EQ(image.rgba[0].a, 100.0 / 255.0);
}

TEST(Precision, Unorm8WidensTheBandToTheStepsAroundIt) {
  reference::ReferenceImage image = Image(1);
  image.bands.resize(1);
  image.bands[0].lo = {0.3f, 1.2f, -0.5f, 0.5f};
  image.bands[0].hi = {0.3001f, 1.3f, 0.0f, 0.5f};
  QuantizeToUnorm8(image);
  const auto& band = image.bands[0];
  EXPECT_LT(band.lo[0], 76.0f / 255.0f);
  EXPECT_GT(band.lo[0], 75.9f / 255.0f);
  EXPECT_GT(band.hi[0], 77.0f / 255.0f);
  EXPECT_LT(band.hi[0], 77.1f / 255.0f);
  EXPECT_LT(band.lo[1], 1.0f);  // an over-bright band clamps to 1, as the framebuffer does
  EXPECT_GT(band.hi[1], 1.0f);
  EXPECT_GT(band.lo[1], 0.999f);
  EXPECT_LT(band.hi[2], 0.001f);
}

TEST(Precision, KeepsTheRequestedNumberOfCoveredPixels) {
  reference::ReferenceImage image = Image(100);
  image.coverage[0] = Coverage::kEmpty;
  KeepProbes(image, 5);
  int covered = 0;
  for (const auto c : image.coverage) covered += c == Coverage::kCovered ? 1 : 0;
  EXPECT_EQ(covered, 5);
  EXPECT_EQ(image.coverage[0], Coverage::kUncertain);  // background is not probed either
}

TEST(Precision, ZeroProbesKeepsEveryPixel) {
  reference::ReferenceImage image = Image(10);
  KeepProbes(image, 0);
  for (const auto c : image.coverage) EXPECT_EQ(c, Coverage::kCovered);
}

}  // namespace
}  // namespace shadecheck
