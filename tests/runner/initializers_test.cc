// Uniforms a binding keeps at their initialisers take the binding's own shader's values (the
// lecture's), whatever the program under test initialises them to: a submission cannot choose
// the values its cases test.
#include <fstream>
#include <iterator>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "harness/cases/case_file.h"
#include "harness/runner/runner.h"
#include "tests/support/gl_session.h"
#include "tests/support/temp_folder.h"

namespace shadecheck {
namespace {

namespace fs = std::filesystem;
using ::testing::ElementsAre;
using ::testing::HasSubstr;

const fs::path kProject = SHADECHECK_SOURCE_DIR;
const std::string kLectureDiffuse = "uniform vec3 diffuse_albedo = vec3(0.5, 0.2, 0.7);";

std::string Slurp(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// A folder holding the lecture's phong.frag with its diffuse albedo initialised to `albedo`.
fs::path PhongWithDiffuse(const TempFolder& scratch, const std::string& albedo) {
  std::string text = Slurp(kProject / "shaders" / "phong.frag");
  const std::size_t at = text.find(kLectureDiffuse);
  EXPECT_NE(at, std::string::npos);
  text.replace(at, kLectureDiffuse.size(), "uniform vec3 diffuse_albedo = " + albedo + ";");
  scratch.Write("sub/phong.frag", text);
  return scratch.root() / "sub";
}

// cases/phong/default_material.toml, which keeps the material's initialisers, run from the
// shader folder `sources` (falling back to the project's shaders/).
CaseResult RunDefaultMaterial(const fs::path& sources, bool graded) {
  auto bindings = LoadBindings(kProject / "shaders");
  EXPECT_TRUE(bindings) << bindings.error().message;
  auto cases = LoadCaseFile(kProject / "cases" / "phong" / "default_material.toml",
                            kProject / "cases", *bindings);
  EXPECT_TRUE(cases) << cases.error().message;
  Suite suite;
  suite.bindings = *bindings;
  suite.cases = *cases;
  suite.source_folders = {sources, kProject / "shaders"};
  Runner runner(testing::TheCompiler(), testing::TheRenderer());
  runner.set_initializers_graded(graded);
  RunResult run = runner.Run(suite, nullptr);
  EXPECT_EQ(run.cases.size(), 1U);
  return run.cases.empty() ? CaseResult{} : run.cases[0];
}

TEST(Initializers, ChangedInitialiserIsOverriddenByTheLecturesAndNoted) {
  const TempFolder scratch;
  const fs::path sub = PhongWithDiffuse(scratch, "vec3(0.9, 0.9, 0.1)");
  const CaseResult result = RunDefaultMaterial(sub, false);
  EXPECT_EQ(result.status, CaseStatus::kPass) << result.message;
  EXPECT_THAT(result.notes,
              ElementsAre((sub / "phong.frag").string() +
                          ":23: uniform 'diffuse_albedo' is initialised to vec3(0.9, 0.9, 0.1), "
                          "by " +
                          (kProject / "shaders" / "phong.frag").lexically_normal().string() +
                          ":23 to vec3(0.5, 0.2, 0.7): the cases test the latter"));
}

TEST(Initializers, GradedChangedInitialiserFailsNamingTheUniform) {
  const TempFolder scratch;
  const CaseResult result =
      RunDefaultMaterial(PhongWithDiffuse(scratch, "vec3(0.9, 0.9, 0.1)"), true);
  EXPECT_EQ(result.status, CaseStatus::kFail);
  EXPECT_THAT(result.message, HasSubstr("the shader initialises 'diffuse_albedo' otherwise than "
                                        "the lecture, and the rubric grades initialisers"));
}

TEST(Initializers, SameValueSpelledOtherwiseIsNoChange) {
  const TempFolder scratch;
  const CaseResult result =
      RunDefaultMaterial(PhongWithDiffuse(scratch, "vec3(0.50, 0.2, 0.70000)"), true);
  EXPECT_EQ(result.status, CaseStatus::kPass) << result.message;
  EXPECT_TRUE(result.notes.empty());
}

TEST(Initializers, LecturesOwnShaderHasNoNotes) {
  const CaseResult result = RunDefaultMaterial(kProject / "shaders", true);
  EXPECT_EQ(result.status, CaseStatus::kPass) << result.message;
  EXPECT_TRUE(result.notes.empty());
}

TEST(Initializers, ResolveGivesTheExpectedValueToTheProgramAndRecordsTheChange) {
  ShaderBinding binding;
  binding.name = "s";
  binding.uniforms = {{"albedo", std::string(kInitializer)}};
  binding.uniform_pos = {{"albedo", SourcePos{"s.toml", 3, 1}}};
  UniformInfo albedo;
  albedo.name = "albedo";
  albedo.type = ValueType::kVec3;
  albedo.type_name = "vec3";
  albedo.initializer = Value::Vec3({0.0, 0.0, 0.0});
  ShaderInterface interface;
  interface.uniforms = {albedo};
  const ValueMap expected = {{"albedo", Value::Vec3({0.7, 0.7, 0.7}).RoundedToFloat()}};
  OwnShader own;
  own.initializers = expected;
  own.uniforms = {"albedo"};
  auto resolved = ResolveUniforms(binding, interface, CaseSpec{}, {}, &own);
  ASSERT_TRUE(resolved) << resolved.error().message;
  EXPECT_EQ(resolved->program.at("albedo"), expected.at("albedo"));
  EXPECT_EQ(resolved->reference.at("albedo"), expected.at("albedo"));
  ASSERT_EQ(resolved->changed_initializers.size(), 1U);
  EXPECT_EQ(resolved->changed_initializers[0].submitted, Value::Vec3({0.0, 0.0, 0.0}));
}

TEST(Initializers, DroppedUniformStillGivesTheReferenceTheExpectedValue) {
  ShaderBinding binding;
  binding.name = "s";
  binding.uniforms = {{"albedo", std::string(kInitializer)}};
  binding.uniform_pos = {{"albedo", SourcePos{"s.toml", 3, 1}}};
  const ValueMap expected = {{"albedo", Value::Vec3({0.7, 0.7, 0.7}).RoundedToFloat()}};
  OwnShader own;
  own.initializers = expected;
  own.uniforms = {"albedo"};
  auto resolved = ResolveUniforms(binding, ShaderInterface{}, CaseSpec{}, {}, &own);
  ASSERT_TRUE(resolved) << resolved.error().message;
  EXPECT_FALSE(resolved->program.contains("albedo"));
  EXPECT_EQ(resolved->reference.at("albedo"), expected.at("albedo"));
}

TEST(Initializers, InitialiserTheBindingsShaderLacksIsAnErrorAtTheBinding) {
  ShaderBinding binding;
  binding.name = "s";
  binding.uniforms = {{"albedo", std::string(kInitializer)}};
  binding.uniform_pos = {{"albedo", SourcePos{"s.toml", 3, 1}}};
  const OwnShader none;
  auto resolved = ResolveUniforms(binding, ShaderInterface{}, CaseSpec{}, {}, &none);
  ASSERT_FALSE(resolved);
  EXPECT_EQ(resolved.error().message,
            "s.toml:3:1: uniform 'albedo' is bound to its initialiser, but s's own shader gives "
            "it none");
}

}  // namespace
}  // namespace shadecheck
