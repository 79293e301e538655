#include "harness/compile/line_directives.h"

#include <gtest/gtest.h>

namespace shadecheck {
namespace {

TEST(LineDirectives, SourceWithoutThemIsUnchanged) {
  const std::string source = "#version 330 core\n// #line 3 in a comment\nvoid main() {}\n";
  EXPECT_EQ(WithoutLineDirectives(source), source);
}

TEST(LineDirectives, DirectiveBecomesBlanksKeepingTheNewline) {
  EXPECT_EQ(WithoutLineDirectives("a\n#line 12 \"shaders/ambient.vert\"\nb\n"),
            "a\n" + std::string(31, ' ') + "\nb\n");
}

TEST(LineDirectives, SpacesAndCommentsBeforeAndInsideAreBlankedToo) {
  EXPECT_EQ(WithoutLineDirectives("  /* c */ # /* d */ line 7 3\nb"), std::string(28, ' ') + "\nb");
}

TEST(LineDirectives, ContinuedDirectiveIsBlankedOverEveryLine) {
  EXPECT_EQ(WithoutLineDirectives("#line \\\n12\nb"), "       \n  \nb");
}

TEST(LineDirectives, OtherDirectivesAndIdentifiersStartingWithLineStay) {
  const std::string source = "#linefeed 3\n#define line 4\nint line = 5;\n";
  EXPECT_EQ(WithoutLineDirectives(source), source);
}

TEST(LineDirectives, DirectiveAfterCodeOnItsLineIsNoDirective) {
  const std::string source = "int a; /* x\ny */ #line 5\n";
  EXPECT_EQ(WithoutLineDirectives(source), source);
}

TEST(LineDirectives, NulBytesAndATrailingBackslashEndTheScan) {
  const std::string garbage("a\0b\n#line 3\n\\", 13);
  EXPECT_EQ(WithoutLineDirectives(garbage), std::string("a\0b\n       \n\\", 13));
}

}  // namespace
}  // namespace shadecheck
