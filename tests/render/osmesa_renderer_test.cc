#include <gtest/gtest.h>

#include "tests/support/gl_session.h"

namespace shadecheck {
namespace {

TEST(OsMesaRenderer, ReportsLlvmpipeCoreProfile) {
  Renderer& renderer = testing::TheRenderer();
  EXPECT_EQ(renderer.name(), "osmesa");
  EXPECT_NE(renderer.gl_version().find("Core Profile"), std::string::npos);
  EXPECT_NE(renderer.gl_version().find("Mesa"), std::string::npos);
  EXPECT_NE(renderer.gl_renderer().find("llvmpipe"), std::string::npos);
}

}  // namespace
}  // namespace shadecheck
