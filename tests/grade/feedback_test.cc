#include "harness/grade/feedback.h"

#include <cstddef>
#include <cstdint>
#include <algorithm>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

namespace shadecheck {
namespace {

// The whole-case check's pixels: exactly one in each block, blocks cut short by the image's edge
// included, and at the suite's sizes every row and every column of the image holds one, so that
// a stripe of wrong pixels one pixel wide is not missed for lying between the checked ones.
TEST(StratifiedMask, OnePixelInEachBlockAndEveryRowAndColumnChecked) {
  for (const auto& [width, height] :
       std::vector<std::pair<int, int>>{{64, 64}, {128, 96}, {256, 256}, {10, 7}}) {
    SCOPED_TRACE(std::to_string(width) + " x " + std::to_string(height));
    constexpr int kStratum = 4;
    const std::vector<std::uint8_t> mask = StratifiedMask(width, height, kStratum);
    ASSERT_EQ(mask.size(), static_cast<std::size_t>(width * height));
    std::set<int> rows;
    std::set<int> columns;
    for (int by = 0; by < height; by += kStratum) {
      for (int bx = 0; bx < width; bx += kStratum) {
        int in_block = 0;
        for (int y = by; y < std::min(by + kStratum, height); ++y) {
          for (int x = bx; x < std::min(bx + kStratum, width); ++x) {
            if (mask[static_cast<std::size_t>(y * width + x)] == 0) continue;
            ++in_block;
            rows.insert(y);
            columns.insert(x);
          }
        }
        EXPECT_EQ(in_block, 1) << "block at " << bx << ", " << by;
      }
    }
    if (width % kStratum == 0 && height % kStratum == 0) {
      EXPECT_EQ(rows.size(), static_cast<std::size_t>(height));
      EXPECT_EQ(columns.size(), static_cast<std::size_t>(width));
    }
  }
  EXPECT_EQ(StratifiedMask(3, 2, 1), std::vector<std::uint8_t>(6, 1));
}

// The share the feedback's sentences give is over the covered pixels: a shader wrong on every
// pixel the quad covers matches none, however much cleared background lies around the quad.
TEST(MatchedFraction, CountsTheCoveredPixelsNotTheBackground) {
  CompareResult comparison;
  comparison.compared = 100;
  comparison.over_tolerance = 72;
  comparison.covered = 72;
  comparison.covered_over_tolerance = 72;
  EXPECT_EQ(MatchedFraction(comparison), 0.0);
  comparison.over_tolerance = 19;  // a background pixel among them
  comparison.covered_over_tolerance = 18;
  EXPECT_EQ(MatchedFraction(comparison), 0.75);
  comparison.covered = 0;  // nothing covered was compared
  comparison.covered_over_tolerance = 0;
  EXPECT_EQ(MatchedFraction(comparison), 0.0);
}

}  // namespace
}  // namespace shadecheck
