// What every back end shares (GlContextRenderer), on each back end and through each front end.
#include <cmath>
#include <tuple>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/support/gl_session.h"

#include "harness/render/gl_backend.h"

namespace shadecheck {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;
using testing::TheCompiler;

// A renderer name and a front end.
class GlBackend : public ::testing::TestWithParam<std::tuple<std::string, Frontend>> {
 protected:
  void SetUp() override {
    renderer_ = testing::RendererForTest(std::get<0>(GetParam()));
    if (renderer_ == nullptr) GTEST_SKIP() << std::get<0>(GetParam()) << " is not available";
  }
  Renderer& TheRenderer() { return *renderer_; }
  Result<ProgramHandle> Load(const CompiledProgram& program) {
    return renderer_->LoadProgram(program, std::get<1>(GetParam()));
  }

 private:
  Renderer* renderer_ = nullptr;
};

std::string ParamName(const ::testing::TestParamInfo<GlBackend::ParamType>& param) {
  return std::get<0>(param.param) + "_" + std::string(FrontendName(std::get<1>(param.param)));
}

INSTANTIATE_TEST_SUITE_P(RenderersAndFrontends, GlBackend,
                         ::testing::Combine(::testing::ValuesIn(testing::RendererNames()),
                                            ::testing::Values(Frontend::kSpirv, Frontend::kGlsl)),
                         ParamName);

// A full-viewport quad as two triangles (clip space = object space).
Mesh FullScreenQuad() {
  Mesh mesh;
  const glm::vec3 n(0, 0, 1);
  const glm::vec4 c(1, 1, 1, 1);
  mesh.vertices = {
      {{-1, -1, 0, 1}, n, c}, {{1, -1, 0, 1}, n, c}, {{1, 1, 0, 1}, n, c}, {{-1, 1, 0, 1}, n, c}};
  mesh.indices = {0, 1, 2, 0, 2, 3};
  return mesh;
}

constexpr const char* kVertex = R"(#version 330 core
uniform vec4 Offset;
in vec4 Position;
void main() { gl_Position = Position + Offset; }
)";

TEST_P(GlBackend, SetsUniformsOfBothStages) {
  const StageSource fs{"t.frag", R"(#version 330 core
uniform vec4 Tint;
uniform float Gain;
out vec4 FragColor;
void main() { FragColor = Tint * Gain; }
)"};
  auto program = TheCompiler().Compile({"t.vert", kVertex}, fs);
  ASSERT_TRUE(program) << program.error().message;
  auto handle = Load(*program);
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

TEST_P(GlBackend, FillsStd140Block) {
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
  auto handle = Load(*program);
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

TEST_P(GlBackend, UniformInitialiserHoldsWhenNotSet) {
  const StageSource fs{"i.frag", R"(#version 420 core
uniform vec3 light_pos = vec3(0.125, 0.25, 0.5);
layout (location = 0) out vec4 color;
void main() { color = vec4(light_pos, 1.0); }
)"};
  auto program = TheCompiler().Compile({"i.vert", kVertex}, fs);
  ASSERT_TRUE(program) << program.error().message;
  auto handle = Load(*program);
  ASSERT_TRUE(handle) << handle.error().message;
  const Mesh mesh = FullScreenQuad();
  DrawCall draw{&mesh, {{"Offset", Value::Vec4({0, 0, 0, 0})}}, {{0, Attribute::kPosition}}};
  auto pixels = TheRenderer().Render(*handle, {2, 2, {0, 0, 0, 0}, false}, {draw});
  ASSERT_TRUE(pixels) << pixels.error().message;
  EXPECT_FLOAT_EQ((*pixels)[0], 0.125f);
  EXPECT_FLOAT_EQ((*pixels)[1], 0.25f);
  EXPECT_FLOAT_EQ((*pixels)[2], 0.5f);
}

TEST_P(GlBackend, UnknownUniformIsAnError) {
  const StageSource fs{"u.frag",
                       "#version 330 core\nout vec4 FragColor;\n"
                       "void main() { FragColor = vec4(1.0); }\n"};
  auto program = TheCompiler().Compile({"u.vert", kVertex}, fs);
  ASSERT_TRUE(program) << program.error().message;
  auto handle = Load(*program);
  ASSERT_TRUE(handle) << handle.error().message;
  const Mesh mesh = FullScreenQuad();
  DrawCall draw{&mesh, {{"Nope", Value::Float(1.0)}}, {{0, Attribute::kPosition}}};
  auto pixels = TheRenderer().Render(*handle, {2, 2, {0, 0, 0, 0}, false}, {draw});
  ASSERT_FALSE(pixels);
  EXPECT_EQ(pixels.error().message, "render: the program has no uniform 'Nope'");
}

TEST_P(GlBackend, ClearsToTheClearColourOutsideGeometry) {
  const StageSource fs{"k.frag",
                       "#version 330 core\nout vec4 FragColor;\n"
                       "void main() { FragColor = vec4(1.0); }\n"};
  auto program = TheCompiler().Compile({"k.vert", kVertex}, fs);
  ASSERT_TRUE(program) << program.error().message;
  auto handle = Load(*program);
  ASSERT_TRUE(handle) << handle.error().message;
  const Mesh mesh = FullScreenQuad();
  // Shifted right by a whole viewport: nothing drawn.
  DrawCall draw{&mesh, {{"Offset", Value::Vec4({2, 0, 0, 0})}}, {{0, Attribute::kPosition}}};
  auto pixels = TheRenderer().Render(*handle, {2, 2, {0.1, 0.2, 0.3, 0.4}, true}, {draw});
  ASSERT_TRUE(pixels) << pixels.error().message;
  EXPECT_FLOAT_EQ((*pixels)[0], 0.1f);
  EXPECT_FLOAT_EQ((*pixels)[3], 0.4f);
}

TEST_P(GlBackend, VertexInputWithoutLocationReadsItsAttribute) {
  // kVertex's Position has no layout(location): both front ends must feed it from the location
  // glslang reflected, with another input beside it.
  const StageSource vs{"a.vert", R"(#version 330 core
in vec4 Color;
in vec4 Position;
out vec4 c;
void main() { c = Color; gl_Position = Position; }
)"};
  const StageSource fs{"a.frag",
                       "#version 330 core\nin vec4 c;\nout vec4 FragColor;\n"
                       "void main() { FragColor = c; }\n"};
  auto program = TheCompiler().Compile(vs, fs);
  ASSERT_TRUE(program) << program.error().message;
  auto handle = Load(*program);
  ASSERT_TRUE(handle) << handle.error().message;
  Mesh mesh = FullScreenQuad();
  for (Vertex& v : mesh.vertices) v.color = glm::vec4(0.25f, 0.5f, 0.75f, 1.0f);
  DrawCall draw{&mesh,
                {},
                {{program->interface.FindInput("Position")->location, Attribute::kPosition},
                 {program->interface.FindInput("Color")->location, Attribute::kColor}}};
  auto pixels = TheRenderer().Render(*handle, {2, 2, {0, 0, 0, 0}, false}, {draw});
  ASSERT_TRUE(pixels) << pixels.error().message;
  EXPECT_FLOAT_EQ((*pixels)[0], 0.25f);
  EXPECT_FLOAT_EQ((*pixels)[2], 0.75f);
}

TEST_P(GlBackend, UniformThatCannotChangeTheImageIsAccepted) {
  const StageSource fs{"r.frag", R"(#version 330 core
uniform float Unused;
uniform vec4 Tint;
out vec4 FragColor;
void main() { FragColor = Tint + 0.0 * Unused; }
)"};
  auto program = TheCompiler().Compile({"r.vert", kVertex}, fs);
  ASSERT_TRUE(program) << program.error().message;
  auto handle = Load(*program);
  ASSERT_TRUE(handle) << handle.error().message;
  const Mesh mesh = FullScreenQuad();
  DrawCall draw{&mesh,
                {{"Offset", Value::Vec4({0, 0, 0, 0})},
                 {"Tint", Value::Vec4({0.5, 0.5, 0.5, 1.0})},
                 {"Unused", Value::Float(3.0)}},
                {{0, Attribute::kPosition}}};
  auto pixels = TheRenderer().Render(*handle, {2, 2, {0, 0, 0, 0}, false}, {draw});
  ASSERT_TRUE(pixels) << pixels.error().message;
  EXPECT_FLOAT_EQ((*pixels)[0], 0.5f);
}

// Mesa's GLSL compiler on its own: what glslang accepts but Mesa rejects is reported at the
// file, line and column Mesa names.
TEST(GlslFrontend, MesaCompileErrorNamesFileLineAndColumn) {
  const StageSource fs{"m.frag",
                       "#version 330 core\nout vec4 FragColor;\n"
                       "void main() { FragColor = vec4(1.0); }\n"};
  auto program = TheCompiler().Compile({"m.vert", kVertex}, fs);
  ASSERT_TRUE(program) << program.error().message;
  // The same program, with the text Mesa is given broken on line 3 (glslang saw the good one).
  program->fragment_source.text = "#version 330 core\nout vec4 FragColor;\nvoid main() { x; }\n";
  auto handle = testing::TheRenderer().LoadProgram(*program, Frontend::kGlsl);
  ASSERT_FALSE(handle);
  EXPECT_THAT(handle.error().message, StartsWith("m.frag:3:"));
  EXPECT_THAT(handle.error().message, HasSubstr("error:"));
  EXPECT_THAT(handle.error().message, HasSubstr("`x'"));
}

// Two renderers used in turn on one thread each render with their own context.
TEST(GlContextRenderer, TwoRenderersTakeTurnsOnOneThread) {
  Renderer* osmesa = testing::RendererForTest("osmesa");
  Renderer* egl = testing::RendererForTest("egl");
  if (osmesa == nullptr || egl == nullptr) GTEST_SKIP() << "needs both back ends";
  const StageSource fs{"t.frag",
                       "#version 330 core\nuniform vec4 Tint;\nout vec4 FragColor;\n"
                       "void main() { FragColor = Tint; }\n"};
  auto program = TheCompiler().Compile({"t.vert", kVertex}, fs);
  ASSERT_TRUE(program) << program.error().message;
  auto on_osmesa = osmesa->LoadProgram(*program);
  auto on_egl = egl->LoadProgram(*program);
  ASSERT_TRUE(on_osmesa && on_egl);
  const Mesh mesh = FullScreenQuad();
  for (int round = 0; round < 3; ++round) {
    for (Renderer* renderer : {osmesa, egl}) {
      const float tint = renderer == osmesa ? 0.25f : 0.75f;
      DrawCall draw{&mesh,
                    {{"Offset", Value::Vec4({0, 0, 0, 0})}, {"Tint", Value::Vec4({tint, 0, 0, 1})}},
                    {{0, Attribute::kPosition}}};
      auto pixels = renderer->Render(renderer == osmesa ? *on_osmesa : *on_egl,
                                     {2, 2, {0, 0, 0, 0}, false}, {draw});
      ASSERT_TRUE(pixels) << pixels.error().message;
      EXPECT_FLOAT_EQ((*pixels)[0], tint) << renderer->name() << " round " << round;
    }
  }
  osmesa->UnloadProgram(*on_osmesa);
  egl->UnloadProgram(*on_egl);
}


TEST_P(GlBackend, Unorm8FramebufferQuantisesAndClamps) {
  const StageSource fs{"q.frag", "#version 330 core\nout vec4 FragColor;\n"
                                 "void main() { FragColor = vec4(0.3, 1.5, -0.2, 0.5); }\n"};
  auto program = TheCompiler().Compile({"q.vert", kVertex}, fs);
  ASSERT_TRUE(program) << program.error().message;
  auto handle = Load(*program);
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
