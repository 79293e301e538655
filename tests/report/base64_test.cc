#include "harness/report/base64.h"

#include <string>

#include <gtest/gtest.h>

namespace shadecheck {
namespace {

TEST(Base64Test, Rfc4648TestVectors) {
  EXPECT_EQ(Base64(""), "");
  EXPECT_EQ(Base64("f"), "Zg==");
  EXPECT_EQ(Base64("fo"), "Zm8=");
  EXPECT_EQ(Base64("foo"), "Zm9v");
  EXPECT_EQ(Base64("foob"), "Zm9vYg==");
  EXPECT_EQ(Base64("fooba"), "Zm9vYmE=");
  EXPECT_EQ(Base64("foobar"), "Zm9vYmFy");
}

TEST(Base64Test, EveryByteValueIncludingNulAndHighBytes) {
  EXPECT_EQ(Base64(std::string("\0\0\0", 3)), "AAAA");
  EXPECT_EQ(Base64("\xFF\xFF\xFF"), "////");
  EXPECT_EQ(Base64("\xFB\xEF\xBE"), "++++");
  EXPECT_EQ(Base64("\x89PNG\r\n\x1A\n"), "iVBORw0KGgo=");
}

}  // namespace
}  // namespace shadecheck
