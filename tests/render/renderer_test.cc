#include <gtest/gtest.h>

#include "harness/render/renderer.h"

namespace shadecheck {
namespace {

TEST(CreateRenderer, UnknownNameIsAnErrorListingTheKnownOnes) {
  auto renderer = CreateRenderer("vulkan");
  ASSERT_FALSE(renderer);
  EXPECT_EQ(renderer.error().message, "render: unknown renderer 'vulkan' (osmesa or egl)");
}

TEST(CreateRenderer, OsMesaIsTheDefaultAndCreatesItsBackEnd) {
  EXPECT_EQ(kRendererNames[0], "osmesa");
  auto renderer = CreateRenderer("osmesa");
  ASSERT_TRUE(renderer) << renderer.error().message;
  EXPECT_EQ((*renderer)->name(), "osmesa");
}

TEST(CreateRenderer, EachBackEndCanBeDestroyedAndCreatedAgain) {
  for (const std::string_view name : kRendererNames) {
    for (int round = 0; round < 2; ++round) {
      auto renderer = CreateRenderer(name);
      if (!renderer && name != "osmesa") break;  // EGL unavailable here: egl_renderer_test says why
      ASSERT_TRUE(renderer) << renderer.error().message;
      EXPECT_EQ((*renderer)->name(), name);
    }
  }
}

TEST(FrontendName, SpellsTheCommandLineValues) {
  EXPECT_EQ(FrontendName(Frontend::kSpirv), "spirv");
  EXPECT_EQ(FrontendName(Frontend::kGlsl), "glsl");
}

}  // namespace
}  // namespace shadecheck
