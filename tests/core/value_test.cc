#include "core/value.h"

#include <gtest/gtest.h>

namespace shadecheck {
namespace {

TEST(Value, GlslSpellingUsesTheShortestFloatThatReadsBack) {
  EXPECT_EQ(GlslSpelling(Value::Vec3({0.9, 0.9, 0.1}).RoundedToFloat()), "vec3(0.9, 0.9, 0.1)");
  EXPECT_EQ(GlslSpelling(Value::Float(128.0)), "128.0");
  EXPECT_EQ(GlslSpelling(Value::Int(-3)), "-3");
  EXPECT_EQ(GlslSpelling(Value::Vec4({0.7, 0.8, 0.9, 0.0})), "vec4(0.7, 0.8, 0.9, 0.0)");
}

TEST(Value, EqualityComparesTypeAndEveryComponent) {
  EXPECT_EQ(Value::Vec3({1, 2, 3}), Value::Vec3({1, 2, 3}));
  EXPECT_NE(Value::Vec3({1, 2, 3}), Value::Vec3({1, 2, 4}));
  EXPECT_NE(Value::Float(1.0), Value::Int(1));
}

}  // namespace
}  // namespace shadecheck
