#include <cmath>

#include <gtest/gtest.h>

#include "tests/support/gl_session.h"

#include "harness/render/renderer.h"

namespace shadecheck {
namespace {

using testing::TheCompiler;
using testing::TheRenderer;

// A full-viewport quad as two triangles (clip space = object space).
Mesh FullScreenQuad() {
  Mesh mesh;
  const glm::vec3 n(0, 0, 1);
  const glm::vec4 c(1, 1, 1, 1);
  mesh.vertices = {{{-1, -1, 0, 1}, n, c}, {{1, -1, 0, 1}, n, c}, {{1, 1, 0, 1}, n, c},
                   {{-1, 1, 0, 1}, n, c}};
  mesh.indices = {0, 1, 2, 0, 2, 3};
  return mesh;
}

constexpr const char* kVertex = R"(#version 330 core
uniform vec4 Offset;
in vec4 Position;
void main() { gl_Position = Position + Offset; }
)";

TEST(OsMesaRenderer, ReportsLlvmpipeCoreProfile) {
  EXPECT_NE(TheRenderer().gl_version().find("Core Profile"), std::string::npos);
  EXPECT_NE(TheRenderer().gl_version().find("Mesa"), std::string::npos);
  EXPECT_NE(TheRenderer().gl_renderer().find("llvmpipe"), std::string::npos);
}

TEST(OsMesaRenderer, SetsUniformsOfBothStagesByReflectedLocation) {
  const StageSource fs{"t.frag", R"(#version 330 core
uniform vec4 Tint;
uniform float Gain;
out vec4 FragColor;
void main() { FragColor = Tint * Gain; }
)"};
  auto program = TheCompiler().Compile({"t.vert", kVertex}, fs);
  ASSERT_TRUE(program) << program.error().message;
  auto handle = TheRenderer().LoadProgram(*program);
  ASSERT_TRUE(handle) << handle.error().message;
  const Mesh mesh = FullScreenQuad();
  DrawCall draw{&mesh,
                {{"Offset", Value::Vec4({0, 0, 0, 0})},
                 {"Tint", Value::Vec4({0.25, 0.5, 0.75, 1.0})},
                 {"Gain", Value::Float(2.0)}},
                {{program->interface.FindInput("Position")->location, Attribute::kPosition}}};
  auto pixels = TheRenderer().Render(*handle, {8, 4, {0, 0, 0, 0}, false}, {draw});
  ASSERT_TRUE(pixels) << pixels.error().message;
  ASSERT_EQ(pixels->size(), 8u * 4u * 4u);
  // Float framebuffer: 1.5 is not clamped to 1.
  EXPECT_FLOAT_EQ((*pixels)[0], 0.5f);
  EXPECT_FLOAT_EQ((*pixels)[1], 1.0f);
  EXPECT_FLOAT_EQ((*pixels)[2], 1.5f);
  EXPECT_FLOAT_EQ((*pixels)[3], 2.0f);
}

TEST(OsMesaRenderer, FillsStd140BlockByReflectedOffsets) {
  const StageSource vs{"b.vert", R"(#version 420 core
layout (location = 0) in vec4 position;
layout (std140) uniform constants { mat4 transform; float scale; vec3 tint; mat3 mix3; };
out vec3 c;
void main() { c = mix3 * (tint * scale); gl_Position = transform * position; }
)"};
  const StageSource fs{"b.frag", R"(#version 420 core
in vec3 c;
layout (location = 0) out vec4 color;
void main() { color = vec4(c, 1.0); }
)"};
  auto program = TheCompiler().Compile(vs, fs);
  ASSERT_TRUE(program) << program.error().message;
  auto handle = TheRenderer().LoadProgram(*program);
  ASSERT_TRUE(handle) << handle.error().message;
  const Mesh mesh = FullScreenQuad();
  // mix3 swaps x and z: columns (0,0,1), (0,1,0), (1,0,0).
  const glm::dmat3 swap(glm::dvec3(0, 0, 1), glm::dvec3(0, 1, 0), glm::dvec3(1, 0, 0));
  DrawCall draw{&mesh,
                {{"transform", Value::Mat4(glm::dmat4(1.0))},
                 {"scale", Value::Float(0.5)},
                 {"tint", Value::Vec3({0.2, 0.4, 0.8})},
                 {"mix3", Value::Mat3(swap)}},
                {{0, Attribute::kPosition}}};
  auto pixels = TheRenderer().Render(*handle, {4, 4, {0, 0, 0, 0}, false}, {draw});
  ASSERT_TRUE(pixels) << pixels.error().message;
  EXPECT_FLOAT_EQ((*pixels)[0], 0.4f);
  EXPECT_FLOAT_EQ((*pixels)[1], 0.2f);
  EXPECT_FLOAT_EQ((*pixels)[2], 0.1f);
}

TEST(OsMesaRenderer, UniformInitialiserHoldsWhenNotSet) {
  const StageSource fs{"i.frag", R"(#version 420 core
uniform vec3 light_pos = vec3(0.125, 0.25, 0.5);
layout (location = 0) out vec4 color;
void main() { color = vec4(light_pos, 1.0); }
)"};
  auto program = TheCompiler().Compile({"i.vert", kVertex}, fs);
  ASSERT_TRUE(program) << program.error().message;
  auto handle = TheRenderer().LoadProgram(*program);
  ASSERT_TRUE(handle) << handle.error().message;
  const Mesh mesh = FullScreenQuad();
  DrawCall draw{&mesh, {{"Offset", Value::Vec4({0, 0, 0, 0})}}, {{0, Attribute::kPosition}}};
  auto pixels = TheRenderer().Render(*handle, {2, 2, {0, 0, 0, 0}, false}, {draw});
  ASSERT_TRUE(pixels) << pixels.error().message;
  EXPECT_FLOAT_EQ((*pixels)[0], 0.125f);
  EXPECT_FLOAT_EQ((*pixels)[1], 0.25f);
  EXPECT_FLOAT_EQ((*pixels)[2], 0.5f);
}

TEST(OsMesaRenderer, UnknownUniformIsAnError) {
  const StageSource fs{"u.frag", "#version 330 core\nout vec4 FragColor;\n"
                                 "void main() { FragColor = vec4(1.0); }\n"};
  auto program = TheCompiler().Compile({"u.vert", kVertex}, fs);
  ASSERT_TRUE(program) << program.error().message;
  auto handle = TheRenderer().LoadProgram(*program);
  ASSERT_TRUE(handle) << handle.error().message;
  const Mesh mesh = FullScreenQuad();
  DrawCall draw{&mesh, {{"Nope", Value::Float(1.0)}}, {{0, Attribute::kPosition}}};
  auto pixels = TheRenderer().Render(*handle, {2, 2, {0, 0, 0, 0}, false}, {draw});
  ASSERT_FALSE(pixels);
  EXPECT_EQ(pixels.error().message, "render: the program has no uniform 'Nope'");
}

TEST(OsMesaRenderer, ClearsToTheClearColourOutsideGeometry) {
  const StageSource fs{"k.frag", "#version 330 core\nout vec4 FragColor;\n"
                                 "void main() { FragColor = vec4(1.0); }\n"};
  auto program = TheCompiler().Compile({"k.vert", kVertex}, fs);
  ASSERT_TRUE(program) << program.error().message;
  auto handle = TheRenderer().LoadProgram(*program);
  ASSERT_TRUE(handle) << handle.error().message;
  const Mesh mesh = FullScreenQuad();
  // Shifted right by a whole viewport: nothing drawn.
  DrawCall draw{&mesh, {{"Offset", Value::Vec4({2, 0, 0, 0})}}, {{0, Attribute::kPosition}}};
  auto pixels = TheRenderer().Render(*handle, {2, 2, {0.1, 0.2, 0.3, 0.4}, true}, {draw});
  ASSERT_TRUE(pixels) << pixels.error().message;
  EXPECT_FLOAT_EQ((*pixels)[0], 0.1f);
  EXPECT_FLOAT_EQ((*pixels)[3], 0.4f);
}

TEST(OsMesaRenderer, Unorm8FramebufferQuantisesAndClamps) {
  const StageSource fs{"q.frag", "#version 330 core\nout vec4 FragColor;\n"
                                 "void main() { FragColor = vec4(0.3, 1.5, -0.2, 0.5); }\n"};
  auto program = TheCompiler().Compile({"q.vert", kVertex}, fs);
  ASSERT_TRUE(program) << program.error().message;
  auto handle = TheRenderer().LoadProgram(*program);
  ASSERT_TRUE(handle) << handle.error().message;
  const Mesh mesh = FullScreenQuad();
  DrawCall draw{&mesh, {{"Offset", Value::Vec4({0, 0, 0, 0})}}, {{0, Attribute::kPosition}}};
  FrameSetup frame{2, 2, {0, 0, 0, 0}, false};
  frame.unorm8 = true;
  auto pixels = TheRenderer().Render(*handle, frame, {draw});
  ASSERT_TRUE(pixels) << pixels.error().message;
  // 0.3 * 255 = 76.5 is stored as 76 or 77; 1.5 and -0.2 clamp to 1 and 0.
  const float red = (*pixels)[0] * 255.0f;
  EXPECT_FLOAT_EQ(red, std::round(red));
  EXPECT_NEAR((*pixels)[0], 0.3, 0.5 / 255.0 + 1e-6);
  EXPECT_FLOAT_EQ((*pixels)[1], 1.0f);
  EXPECT_FLOAT_EQ((*pixels)[2], 0.0f);
  // The same renderer goes back to float for the next frame.
  frame.unorm8 = false;
  auto floats = TheRenderer().Render(*handle, frame, {draw});
  ASSERT_TRUE(floats) << floats.error().message;
  EXPECT_FLOAT_EQ((*floats)[0], 0.3f);
  EXPECT_FLOAT_EQ((*floats)[1], 1.5f);
}

}  // namespace
}  // namespace shadecheck
