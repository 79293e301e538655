#include "harness/report/markup.h"

#include <gtest/gtest.h>

namespace shadecheck {
namespace {

TEST(EscapeMarkupTest, EscapesTheFiveSpecialCharacters) {
  EXPECT_EQ(EscapeMarkup(R"(a<b>&"c"'d')"), "a&lt;b&gt;&amp;&quot;c&quot;&#39;d&#39;");
}

TEST(EscapeMarkupTest, KeepsValidUtf8) {
  EXPECT_EQ(EscapeMarkup("Gouraud — ∞ ü"), "Gouraud — ∞ ü");
}

TEST(XmlSafeTextTest, ReplacesInvalidUtf8) {
  EXPECT_EQ(XmlSafeText("a\xff"
                        "b\xc3"),
            "a\xEF\xBF\xBD"
            "b\xEF\xBF\xBD");
  EXPECT_EQ(XmlSafeText("\xc0\xaf"), "\xEF\xBF\xBD\xEF\xBF\xBD");  // overlong '/'
}

TEST(XmlSafeTextTest, ReplacesControlCharactersButKeepsWhitespace) {
  EXPECT_EQ(XmlSafeText(std::string("a\x01"
                                    "b\tc\nd\re\0f",
                                    11)),
            "a\xEF\xBF\xBD"
            "b\tc\nd\re\xEF\xBF\xBD"
            "f");
}

TEST(XmlSafeTextTest, ReplacesSurrogatesAndNonCharacters) {
  EXPECT_EQ(XmlSafeText("\xed\xa0\x80"), "\xEF\xBF\xBD");  // U+D800
  EXPECT_EQ(XmlSafeText("\xef\xbf\xbe"), "\xEF\xBF\xBD");  // U+FFFE
}

}  // namespace
}  // namespace shadecheck
