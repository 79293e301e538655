#include "harness/cases/sweep_table.h"

#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace shadecheck {
namespace {

using ::testing::ElementsAre;
using ::testing::Pair;

toml::table Parse(std::string_view text) { return toml::parse(text, std::string_view("t.toml")); }

// Every key may be swept: the case file's own check is not what these tests are about.
Result<void> AnyKey(const std::string&, const SourcePos&) { return {}; }

TEST(ReadSweep, ListsAnArraysValuesAsPrinted) {
  const toml::table file = Parse("[sweep]\n\"material.shininess\" = [8, 32]\n");
  std::vector<std::unique_ptr<toml::node>> owned;
  auto axes = ReadSweep("t.toml", *file["sweep"].as_table(), AnyKey, &owned);
  ASSERT_TRUE(axes.has_value()) << axes.error().message;
  ASSERT_EQ(axes->size(), 1u);
  EXPECT_EQ((*axes)[0].path, "material.shininess");
  EXPECT_THAT((*axes)[0].printed, ElementsAre("8", "32"));
}

TEST(ReadSweep, SpacesARangeEvenlyWithBothEndsIncluded) {
  const toml::table file = Parse("[sweep]\nx = { from = 0, to = 1, steps = 3 }\n");
  std::vector<std::unique_ptr<toml::node>> owned;
  auto axes = ReadSweep("t.toml", *file["sweep"].as_table(), AnyKey, &owned);
  ASSERT_TRUE(axes.has_value()) << axes.error().message;
  ASSERT_EQ(axes->size(), 1u);
  EXPECT_THAT((*axes)[0].printed, ElementsAre("0", "0.5", "1"));
}

TEST(ReadSweep, RefusesAnEmptyListAtItsKey) {
  const toml::table file = Parse("[sweep]\nx = []\n");
  std::vector<std::unique_ptr<toml::node>> owned;
  auto axes = ReadSweep("t.toml", *file["sweep"].as_table(), AnyKey, &owned);
  ASSERT_FALSE(axes.has_value());
  EXPECT_EQ(axes.error().message, "t.toml:2:5: sweep 'x' lists no values");
}

TEST(ExpandSweep, WithoutAxesGivesOnePointThatOverridesNothing) {
  const std::vector<SweepPoint> points = ExpandSweep({});
  ASSERT_EQ(points.size(), 1u);
  EXPECT_TRUE(points[0].overrides.empty());
  EXPECT_TRUE(points[0].params.empty());
}

TEST(ExpandSweep, VariesTheFirstAxisSlowest) {
  const toml::table file = Parse("[sweep]\na = [1, 2]\nb = [3, 4]\n");
  std::vector<std::unique_ptr<toml::node>> owned;
  auto axes = ReadSweep("t.toml", *file["sweep"].as_table(), AnyKey, &owned);
  ASSERT_TRUE(axes.has_value()) << axes.error().message;
  const std::vector<SweepPoint> points = ExpandSweep(*axes);
  ASSERT_EQ(points.size(), 4u);
  EXPECT_THAT(points[1].params, ElementsAre(Pair("a", "1"), Pair("b", "4")));
  EXPECT_THAT(points[2].params, ElementsAre(Pair("a", "2"), Pair("b", "3")));
}

}  // namespace
}  // namespace shadecheck
