#include <gtest/gtest.h>

#include "tests/support/gl_session.h"

namespace shadecheck {
namespace {

TEST(EglRenderer, ReportsLlvmpipeCoreProfile) {
  Renderer* renderer = testing::RendererForTest("egl");
  if (renderer == nullptr) GTEST_SKIP() << "EGL cannot create a context here";
  EXPECT_EQ(renderer->name(), "egl");
  EXPECT_NE(renderer->gl_version().find("4.5 (Core Profile)"), std::string::npos);
  EXPECT_NE(renderer->gl_version().find("Mesa"), std::string::npos);
  EXPECT_NE(renderer->gl_renderer().find("llvmpipe"), std::string::npos);
}

TEST(EglRenderer, SameMesaAsOsMesa) {
  // Both back ends load the same Mesa build, so its version string is the same.
  Renderer* renderer = testing::RendererForTest("egl");
  if (renderer == nullptr) GTEST_SKIP() << "EGL cannot create a context here";
  EXPECT_EQ(renderer->gl_version(), testing::TheRenderer().gl_version());
  EXPECT_EQ(renderer->gl_renderer(), testing::TheRenderer().gl_renderer());
}

}  // namespace
}  // namespace shadecheck
