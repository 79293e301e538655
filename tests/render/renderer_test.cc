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

// A mesh of one triangle, and one draw of it with a uniform.
struct OneDraw {
  Mesh mesh{.vertices = {Vertex{}, Vertex{}, Vertex{}}, .indices = {0, 1, 2}};
  FrameSetup frame{.width = 4, .height = 4};
  std::vector<DrawCall> Draws(float uniform) const {
    return {DrawCall{.mesh = &mesh,
                     .uniforms = {{"k", Value::Float(uniform)}},
                     .attributes = {{.location = 0, .attribute = Attribute::kPosition}}}};
  }
};

TEST(DrawInputBytes, SameInputsGiveTheSameBytes) {
  const OneDraw a;
  const OneDraw b;
  EXPECT_EQ(DrawInputBytes(a.frame, a.Draws(0.5F)), DrawInputBytes(b.frame, b.Draws(0.5F)));
}

TEST(DrawInputBytes, EachInputChangesThem) {
  const OneDraw base;
  const std::string bytes = DrawInputBytes(base.frame, base.Draws(0.5F));
  EXPECT_NE(DrawInputBytes(base.frame, base.Draws(0.25F)), bytes);  // a uniform
  FrameSetup frame = base.frame;
  frame.depth_test = true;
  EXPECT_NE(DrawInputBytes(frame, base.Draws(0.5F)), bytes);  // the frame
  OneDraw moved;
  moved.mesh.vertices[1].position.x = 1.0F;
  EXPECT_NE(DrawInputBytes(moved.frame, moved.Draws(0.5F)), bytes);  // the mesh
  std::vector<DrawCall> draws = base.Draws(0.5F);
  draws[0].attributes[0].attribute = Attribute::kNormal;
  EXPECT_NE(DrawInputBytes(base.frame, draws), bytes);  // an attribute
}

}  // namespace
}  // namespace shadecheck
