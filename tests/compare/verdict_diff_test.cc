#include "harness/compare/verdict_diff.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

namespace shadecheck {
namespace {

constexpr float kNan = std::numeric_limits<float>::quiet_NaN();

// A banded comparison of a 3-pixel-wide image: error_map 0 inside the band, the excess outside.
CompareResult Banded(std::vector<float> error_map) {
  CompareResult c;
  c.used_bands = true;
  c.abs_tolerance = 0.0;
  c.error_map = std::move(error_map);
  return c;
}

TEST(CompareVerdicts, BothInsideTheBandAgreeWhateverTheirValues) {
  EXPECT_EQ(CompareVerdicts(Banded({0, 0, 0}), Banded({0, 0, 0}), 3).pixels, 0);
}

TEST(CompareVerdicts, BothOutsideTheBandAgree) {
  EXPECT_EQ(CompareVerdicts(Banded({0.5f, 0, 0}), Banded({0.25f, 0, 0}), 3).pixels, 0);
}

TEST(CompareVerdicts, OneOutsideIsADisagreementAtItsPosition) {
  const VerdictDiff diff =
      CompareVerdicts(Banded({0, 0, 0, 0, 0.1f, 0}), Banded({0, 0, 0, 0, 0, 0}), 3);
  EXPECT_EQ(diff.pixels, 1);
  ASSERT_EQ(diff.first.size(), 1u);
  EXPECT_EQ(diff.first[0], (PixelPosition{1, 1}));
}

TEST(CompareVerdicts, ExcludedPixelsAgree) {
  EXPECT_EQ(CompareVerdicts(Banded({kNan, 0, 0}), Banded({kNan, 0, 0}), 3).pixels, 0);
}

TEST(CompareVerdicts, ListsTheFirstFewAndCountsAll) {
  std::vector<float> out(12, 1.0f);
  const VerdictDiff diff = CompareVerdicts(Banded(out), Banded(std::vector<float>(12, 0)), 3);
  EXPECT_EQ(diff.pixels, 12);
  ASSERT_EQ(diff.first.size(), static_cast<size_t>(kListedDisagreements));
  EXPECT_EQ(diff.first[4], (PixelPosition{1, 1}));
}

TEST(CompareVerdicts, WithoutBandsTheToleranceDecides) {
  CompareResult a;
  a.abs_tolerance = 0.01;
  a.error_map = {0.005f, 0.02f};
  CompareResult b = a;
  b.error_map = {0.02f, 0.02f};
  const VerdictDiff diff = CompareVerdicts(a, b, 2);
  EXPECT_EQ(diff.pixels, 1);
  EXPECT_EQ(diff.first[0], (PixelPosition{0, 0}));
}

}  // namespace
}  // namespace shadecheck
