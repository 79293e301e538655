#include "harness/compile/compiler.h"

#include <set>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/support/gl_session.h"

namespace shadecheck {
namespace {

using ::testing::HasSubstr;

using testing::TheCompiler;

Result<CompiledProgram> CompileShaderFiles(const std::string& name) {
  const std::string dir = std::string(SHADECHECK_SOURCE_DIR) + "/shaders/";
  auto vs = ReadStage(dir + name + ".vert");
  auto fs = ReadStage(dir + name + ".frag");
  if (!vs) return std::unexpected(vs.error());
  if (!fs) return std::unexpected(fs.error());
  return TheCompiler().Compile(*vs, *fs);
}

constexpr const char* kPassThroughVertex = R"(#version 330 core
in vec4 VertexPosition;
void main() { gl_Position = VertexPosition; }
)";

// A fragment stage writing its colour input, after a #version line.
constexpr const char* kColorFragmentBody = R"(in vec4 Color;
out vec4 FragColor;
void main() { FragColor = Color; }
)";

TEST(Compiler, LocationsAreUniqueAcrossStages) {
  // Each stage alone would give both of its first uniforms location 0.
  const StageSource vs{"a.vert", R"(#version 330 core
uniform mat4 M;
uniform vec4 Offset;
in vec4 P;
void main() { gl_Position = M * P + Offset; }
)"};
  const StageSource fs{"a.frag", R"(#version 330 core
uniform vec4 Tint;
uniform float Gain;
out vec4 FragColor;
void main() { FragColor = Tint * Gain; }
)"};
  auto program = TheCompiler().Compile(vs, fs);
  ASSERT_TRUE(program) << program.error().message;
  std::set<int> locations;
  for (const UniformInfo& u : program->interface.uniforms) {
    ASSERT_GE(u.location, 0) << u.name;
    EXPECT_TRUE(locations.insert(u.location).second) << u.name << " shares location " << u.location;
  }
  EXPECT_EQ(locations.size(), 4u);
}

TEST(Compiler, ReflectsUniformTypesOfTheDirectionalShader) {
  auto program = CompileShaderFiles("directional");
  ASSERT_TRUE(program) << program.error().message;
  const ShaderInterface& i = program->interface;
  ASSERT_NE(i.FindUniform("NormalMatrix"), nullptr);
  EXPECT_EQ(i.FindUniform("NormalMatrix")->type, ValueType::kMat3);
  EXPECT_EQ(i.FindUniform("MVPMatrix")->type, ValueType::kMat4);
  EXPECT_EQ(i.FindUniform("LightColor")->type, ValueType::kVec3);
  EXPECT_EQ(i.FindUniform("Shininess")->type, ValueType::kFloat);
  EXPECT_EQ(i.uniforms.size(), 8u);
}

TEST(Compiler, ReflectsVertexInputsWithDistinctLocations) {
  auto program = CompileShaderFiles("directional");
  ASSERT_TRUE(program) << program.error().message;
  const ShaderInterface& i = program->interface;
  ASSERT_EQ(i.inputs.size(), 3u);
  std::set<int> locations;
  for (const InputInfo& in : i.inputs) locations.insert(in.location);
  EXPECT_EQ(locations.size(), 3u);
  ASSERT_NE(i.FindInput("VertexNormal"), nullptr);
  EXPECT_EQ(i.FindInput("VertexNormal")->type, ValueType::kVec3);
}

TEST(Compiler, BuiltInInputsAreNotReflectedAsVertexInputs) {
  const StageSource vs{"id.vert", R"(#version 330 core
in vec4 VertexPosition;
out vec4 Color;
void main() {
  Color = vec4(float(gl_VertexID), float(gl_InstanceID), 0.0, 1.0);
  gl_Position = VertexPosition;
}
)"};
  const StageSource fs{"id.frag", std::string("#version 330 core\n") + kColorFragmentBody};
  auto program = TheCompiler().Compile(vs, fs);
  ASSERT_TRUE(program) << program.error().message;
  ASSERT_EQ(program->interface.inputs.size(), 1u);
  EXPECT_EQ(program->interface.inputs[0].name, "VertexPosition");
}

TEST(Compiler, ReflectsStd140BlockOffsets) {
  const StageSource vs{"b.vert", R"(#version 420 core
layout (location = 0) in vec4 position;
layout (std140) uniform constants {
    mat4 mv_matrix;
    float scale;
    vec3 tint;
    mat3 normal_matrix;
};
out vec3 c;
void main() { c = tint * scale + normal_matrix[0]; gl_Position = mv_matrix * position; }
)"};
  const StageSource fs{"b.frag", R"(#version 420 core
in vec3 c;
layout (location = 0) out vec4 color;
void main() { color = vec4(c, 1.0); }
)"};
  auto program = TheCompiler().Compile(vs, fs);
  ASSERT_TRUE(program) << program.error().message;
  const ShaderInterface& i = program->interface;
  ASSERT_EQ(i.blocks.size(), 1u);
  EXPECT_EQ(i.blocks[0].name, "constants");
  // std140: mat4 64 bytes; float at 64; vec3 aligned to 16 -> 80; mat3 columns of 16 -> 96.
  EXPECT_EQ(i.FindUniform("mv_matrix")->offset, 0);
  EXPECT_EQ(i.FindUniform("scale")->offset, 64);
  EXPECT_EQ(i.FindUniform("tint")->offset, 80);
  EXPECT_EQ(i.FindUniform("normal_matrix")->offset, 96);
  EXPECT_EQ(i.blocks[0].size, 144);
  EXPECT_EQ(i.FindUniform("tint")->block, 0);
  EXPECT_GE(i.blocks[0].binding, 0);
}

TEST(Compiler, DeclaredUniformsAreEveryOneTheSourcesWriteUsedOrNot) {
  const StageSource vs{"d.vert", R"(#version 420 core
layout (location = 0) in vec4 position;
layout (std140) uniform constants {
    mat4 mvp;
    mat4 view_matrix;
};
uniform vec3 a, b;
uniform highp float c;
void main() { gl_Position = mvp * position + vec4(a, 0.0); }
)"};
  const StageSource fs{"d.frag", R"(#version 420 core
uniform vec4 tint;
uniform vec4 unused_tint;
layout (location = 0) out vec4 color;
void main() { vec4 local_name = tint; color = local_name; }
)"};
  auto program = TheCompiler().Compile(vs, fs);
  ASSERT_TRUE(program) << program.error().message;
  // Reflection keeps what is used; the declared ones are all of them, block members included,
  // and neither locals nor the block's own name.
  EXPECT_EQ(program->interface.FindUniform("view_matrix"), nullptr);
  EXPECT_EQ(program->interface.FindUniform("b"), nullptr);
  EXPECT_EQ(program->declared_uniforms,
            (std::set<std::string>{"a", "b", "c", "mvp", "tint", "unused_tint", "view_matrix"}));
}

TEST(Compiler, KeepsUniformInitialisers) {
  const StageSource fs{"c.frag", R"(#version 420 core
uniform vec3 light_pos = vec3(100.0, 50.0, -2.5);
uniform float specular_power = 128.0;
layout (location = 0) out vec4 color;
void main() { color = vec4(light_pos * specular_power, 1.0); }
)"};
  auto program = TheCompiler().Compile({"c.vert", kPassThroughVertex}, fs);
  ASSERT_TRUE(program) << program.error().message;
  const UniformInfo* light = program->interface.FindUniform("light_pos");
  ASSERT_NE(light, nullptr);
  ASSERT_TRUE(light->initializer.has_value());
  EXPECT_EQ(light->initializer->AsVec3(), glm::dvec3(100.0, 50.0, -2.5));
  ASSERT_TRUE(program->interface.FindUniform("specular_power")->initializer.has_value());
  EXPECT_EQ(program->interface.FindUniform("specular_power")->initializer->v[0], 128.0);
}

TEST(Compiler, SourceTheSpirvPathRefusesHasNoSpirvAndSaysWhy) {
  const StageSource fs{"b.frag", R"(#version 330 core
uniform bool invert;
out vec4 color;
void main() { color = invert ? vec4(1.0) : vec4(0.0); }
)"};
  auto program = TheCompiler().Compile({"ok.vert", kPassThroughVertex}, fs);
  ASSERT_TRUE(program) << program.error().message;
  EXPECT_TRUE(program->vertex_spirv.empty());
  EXPECT_TRUE(program->fragment_spirv.empty());
  EXPECT_THAT(program->spirv_refusal,
              ::testing::StartsWith("b.frag: error: SPIR-V validation (OpenGL 4.5) failed: "));
  const UniformInfo* invert = program->interface.FindUniform("invert");
  ASSERT_NE(invert, nullptr);
  EXPECT_FALSE(invert->type.has_value());  // a type shadecheck cannot set
}

TEST(Compiler, PlainGlslProgramsInputsGetTheLowestFreeLocations) {
  const StageSource vs{"old.vert", R"(#version 150 core
in vec4 VertexPosition;
in vec4 VertexColor;
out vec4 Color;
void main() { Color = VertexColor; gl_Position = VertexPosition; }
)"};
  const StageSource fs{"old.frag", std::string("#version 150 core\n") + kColorFragmentBody};
  auto program = TheCompiler().Compile(vs, fs);
  ASSERT_TRUE(program) << program.error().message;
  EXPECT_THAT(program->spirv_refusal, HasSubstr("require version 330"));
  std::set<int> locations;
  for (const InputInfo& in : program->interface.inputs) locations.insert(in.location);
  EXPECT_EQ(locations, (std::set<int>{0, 1}));
}

TEST(Compiler, SpirvProgramRefusesNothing) {
  auto program = CompileShaderFiles("directional");
  ASSERT_TRUE(program) << program.error().message;
  EXPECT_EQ(program->spirv_refusal, "");
  EXPECT_FALSE(program->fragment_spirv.empty());
}

TEST(Compiler, SyntaxErrorNamesFileAndLine) {
  const StageSource fs{"shaders/broken.frag",
                       "#version 330 core\nout vec4 FragColor;\n"
                       "void main() {\n  FragColor = vec4(1.0)\n}\n"};
  auto program = TheCompiler().Compile({"ok.vert", kPassThroughVertex}, fs);
  ASSERT_FALSE(program);
  EXPECT_THAT(program.error().message, HasSubstr("shaders/broken.frag:5: error: "));
}

TEST(Compiler, UndeclaredIdentifierIsReportedWithItsName) {
  const StageSource fs{"x.frag",
                       "#version 330 core\nout vec4 FragColor;\n"
                       "void main() { FragColor = Colour; }\n"};
  auto program = TheCompiler().Compile({"ok.vert", kPassThroughVertex}, fs);
  ASSERT_FALSE(program);
  EXPECT_EQ(program.error().message,
            "x.frag:3: error: 'Colour' : undeclared identifier\n"
            "x.frag:3: error: 'assign' :  cannot convert from ' temp float' to"
            " ' out 4-component vector of float'");
}

TEST(Compiler, LinkErrorNamesBothStages) {
  const StageSource fs{"y.frag",
                       "#version 330 core\nin vec3 Missing;\nout vec4 FragColor;\n"
                       "void main() { FragColor = vec4(Missing, 1.0); }\n"};
  const StageSource vs{"y.vert", "#version 330 core\nvoid helper() {}\n"};
  auto program = TheCompiler().Compile(vs, fs);
  ASSERT_FALSE(program);
  EXPECT_THAT(program.error().message, HasSubstr("y.vert + y.frag: error: "));
}

TEST(Compiler, LineDirectiveNamingAnotherFileDoesNotMoveTheError) {
  const StageSource fs{"alice/x.frag",
                       "#version 330 core\n"
                       "#extension GL_GOOGLE_cpp_style_line_directive : enable\n"
                       "#line 12 \"shaders/ambient.vert\"\n"
                       "layout(location = 0) out vec4 FragColor;\n"
                       "void main() { FragColor = vec4(Colour); }\n"};
  auto program = TheCompiler().Compile({"ok.vert", kPassThroughVertex}, fs);
  ASSERT_FALSE(program);
  EXPECT_EQ(program.error().message, "alice/x.frag:5: error: 'Colour' : undeclared identifier");
}

TEST(Compiler, LineDirectiveWithASourceNumberDoesNotMoveTheError) {
  const StageSource fs{"alice/x.frag",
                       "#version 330 core\n"
                       "layout(location = 0) out vec4 FragColor;\n"
                       "#line 500 3\n"
                       "void main() { FragColor = vec4(Colour); }\n"};
  auto program = TheCompiler().Compile({"ok.vert", kPassThroughVertex}, fs);
  ASSERT_FALSE(program);
  EXPECT_EQ(program.error().message, "alice/x.frag:4: error: 'Colour' : undeclared identifier");
}

TEST(Compiler, RecursionErrorKeepsTheFunctionsNamed) {
  const StageSource fs{"r.frag",
                       "#version 330 core\n"
                       "layout(location = 0) out vec4 FragColor;\n"
                       "float g(float x);\n"
                       "float f(float x) { return g(x) + 1.0; }\n"
                       "float g(float x) { return f(x) * 0.5; }\n"
                       "void main() { FragColor = vec4(f(1.0)); }\n"};
  auto program = TheCompiler().Compile({"ok.vert", kPassThroughVertex}, fs);
  ASSERT_FALSE(program);
  EXPECT_EQ(program.error().message,
            "ok.vert + r.frag: error: Linking fragment stage: Recursion detected:\n"
            "ok.vert + r.frag: error: f(f1; calling g(f1;");
}

}  // namespace
}  // namespace shadecheck
