// Uniforms resolved for a program that adds some beyond its binding's own shader.
#include "harness/runner/uniforms.h"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tests/support/temp_folder.h"

namespace shadecheck {
namespace {

// A binding "s.toml" that binds nothing, and an interface of default-block uniforms.
ShaderBinding BindsNothing() {
  ShaderBinding binding;
  binding.name = "s";
  binding.path = "s.toml";
  return binding;
}

UniformInfo Uniform(const std::string& name, std::optional<ValueType> type,
                    const std::string& type_name) {
  UniformInfo u;
  u.name = name;
  u.type = type;
  u.type_name = type_name;
  return u;
}

const std::string kNoValue =
    " has no value: bind it in [uniforms], set it in the case's [uniforms], or give it an "
    "initialiser in the shader";

TEST(ResolveUniforms, UniformsBeyondTheOwnShaderAreLeftAtGlsValue) {
  ShaderInterface interface;
  interface.uniforms = {Uniform("Bones[0]", std::nullopt, "mat4[4]"),
                        Uniform("Mode", ValueType::kInt, "int"),
                        Uniform("Tint", ValueType::kVec3, "vec3")};
  const OwnShader own;
  auto resolved = ResolveUniforms(BindsNothing(), interface, CaseSpec{}, {}, &own);
  ASSERT_TRUE(resolved) << resolved.error().message;
  EXPECT_TRUE(resolved->program.empty());
  EXPECT_TRUE(resolved->reference.empty());
}

TEST(ResolveUniforms, OwnShadersUniformThatNothingSetsIsAnErrorAtTheBinding) {
  ShaderInterface interface;
  interface.uniforms = {Uniform("Tint", ValueType::kVec3, "vec3")};
  OwnShader own;
  own.uniforms = {"Tint"};
  auto resolved = ResolveUniforms(BindsNothing(), interface, CaseSpec{}, {}, &own);
  ASSERT_FALSE(resolved);
  EXPECT_EQ(resolved.error().message, "s.toml: uniform 'Tint' (vec3)" + kNoValue);
  // Without an own shader the interface is its own: the same error.
  auto alone = ResolveUniforms(BindsNothing(), interface, CaseSpec{}, {});
  ASSERT_FALSE(alone);
  EXPECT_EQ(alone.error().message, resolved.error().message);
}

TEST(ResolveUniforms, UniformTheOwnShaderDeclaresButLeavesUnusedIsItsToo) {
  ShaderInterface interface;
  interface.uniforms = {Uniform("Bones[0]", std::nullopt, "mat4[4]")};
  OwnShader own;
  own.fragment = {"s.frag", "#version 330 core\nuniform vec3 Tint;\nuniform mat4 Bones[4];\n"};
  auto resolved = ResolveUniforms(BindsNothing(), interface, CaseSpec{}, {}, &own);
  ASSERT_FALSE(resolved);
  EXPECT_EQ(resolved.error().message,
            "s.toml: shader uniform 'Bones[0]' (mat4[4]) has a type shadecheck cannot set");
  interface.uniforms = {Uniform("Tint", ValueType::kInt, "int")};  // retyped: still its
  resolved = ResolveUniforms(BindsNothing(), interface, CaseSpec{}, {}, &own);
  ASSERT_FALSE(resolved);
  EXPECT_EQ(resolved.error().message, "s.toml: uniform 'Tint' (int)" + kNoValue);
}

TEST(ResolveUniforms, BlockMemberBeyondTheOwnShaderIsStillAnError) {
  // GL gives a block no value: its buffer is the application's to bind.
  ShaderInterface interface;
  UniformInfo member = Uniform("Extra.tint", ValueType::kVec3, "vec3");
  member.block = 0;
  member.offset = 0;
  interface.uniforms = {member};
  interface.blocks = {UniformBlockInfo{"Extra", 0, 16}};
  const OwnShader own;
  auto resolved = ResolveUniforms(BindsNothing(), interface, CaseSpec{}, {}, &own);
  ASSERT_FALSE(resolved);
  EXPECT_EQ(resolved.error().message, "s.toml: uniform 'Extra.tint' (vec3)" + kNoValue);
}

TEST(ResolveUniforms, InitialisedUniformBeyondTheOwnShaderIsGivenItsInitialiser) {
  ShaderInterface interface;
  interface.uniforms = {Uniform("Tint", ValueType::kVec3, "vec3")};
  interface.uniforms[0].initializer = Value::Vec3({0.25, 0.5, 1.0});
  const OwnShader own;
  auto resolved = ResolveUniforms(BindsNothing(), interface, CaseSpec{}, {}, &own);
  ASSERT_TRUE(resolved) << resolved.error().message;
  EXPECT_EQ(resolved->program.at("Tint"), Value::Vec3({0.25, 0.5, 1.0}));
}

// A binding of uniforms `names` (bound to "model"), each at line 10 + its index.
ShaderBinding Binds(const std::filesystem::path& folder, const std::vector<std::string>& names) {
  ShaderBinding binding = BindsNothing();
  binding.path = (folder / "s.toml").string();
  binding.folder = folder;
  binding.vertex_file = "s.vert";
  binding.fragment_file = "s.frag";
  for (std::size_t i = 0; i < names.size(); ++i) {
    binding.uniforms[names[i]] = "model";
    binding.uniform_pos[names[i]] = SourcePos{binding.path, 10 + static_cast<int>(i), 1};
  }
  return binding;
}

TEST(CheckBoundUniformsDeclared, AUniformTheShaderDoesNotDeclareIsAnErrorAtItsBinding) {
  const TempFolder scratch;
  OwnShader own;
  own.uniforms = {"model"};            // reflected
  own.declared = {"model", "unused"};  // declared, one left unused
  EXPECT_TRUE(CheckBoundUniformsDeclared(Binds(scratch.root(), {"model", "unused"}), own));

  const ShaderBinding lying = Binds(scratch.root(), {"model", "shininess"});
  auto checked = CheckBoundUniformsDeclared(lying, own);
  ASSERT_FALSE(checked);
  EXPECT_EQ(checked.error().message,
            lying.path + ":11:1: [uniforms] binds 'shininess', which s.vert and s.frag do not "
                         "declare: bind only the shader's own uniforms (a constant the shader "
                         "writes goes in [model] as a number, docs/models.md)");
}

TEST(CheckBoundUniformsDeclared, AUniformOnlyTheCorrectedVariantDeclaresIsItsToo) {
  const TempFolder scratch;
  OwnShader own;
  own.declared = {"model"};
  const ShaderBinding binding = Binds(scratch.root(), {"model", "M"});
  EXPECT_FALSE(CheckBoundUniformsDeclared(binding, own)) << "no fixed/ variant yet";
  scratch.Write("fixed/s.vert", "#version 330\nuniform mat4 M;\nvoid main() {}\n");
  EXPECT_TRUE(CheckBoundUniformsDeclared(binding, own));
  // A hostile key is no identifier: refused, not taken as a pattern.
  EXPECT_FALSE(CheckBoundUniformsDeclared(Binds(scratch.root(), {"M|model("}), own));
}

}  // namespace
}  // namespace shadecheck
