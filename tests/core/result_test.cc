#include "core/result.h"

#include <gtest/gtest.h>

namespace shadecheck {
namespace {

TEST(At, FormatsPathLineAndColumn) {
  EXPECT_EQ(At(SourcePos{"cases/x.toml", 4, 1}, "unknown key 'colour' in [quad]"),
            "cases/x.toml:4:1: unknown key 'colour' in [quad]");
}

TEST(At, LeavesOutAnUnknownLine) {
  EXPECT_EQ(At(SourcePos{"cases/x.toml", 0, 0}, "cannot open file"),
            "cases/x.toml: cannot open file");
}

TEST(Fail, GivesTheErrorItsMessage) {
  const Result<int> failed = Fail("x.toml:3:1: unknown key 'foo'");
  ASSERT_FALSE(failed);
  EXPECT_EQ(failed.error().message, "x.toml:3:1: unknown key 'foo'");
}

}  // namespace
}  // namespace shadecheck
