// End to end through real glslang and each GL back end: the lecture cases pass, wrong shaders
// do not.
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/support/gl_session.h"

#include "harness/runner/runner.h"
#include "tests/support/temp_folder.h"

namespace shadecheck {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

const fs::path kProject = SHADECHECK_SOURCE_DIR;

using testing::TheCompiler;

std::string ReadFile(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// The project's cases of `file` (relative to cases/), run on shader sources from `sources` with
// the binding files of `bindings_folder`.
RunResult RunCaseFile(Renderer& renderer, const fs::path& file, const fs::path& sources,
                      const fs::path& bindings_folder = kProject / "shaders") {
  auto bindings = LoadBindings(bindings_folder);
  EXPECT_TRUE(bindings) << bindings.error().message;
  auto cases = LoadCaseFile(kProject / "cases" / file, kProject / "cases", *bindings);
  EXPECT_TRUE(cases) << cases.error().message;
  Suite suite;
  suite.bindings = *bindings;
  suite.cases = *cases;
  suite.source_folders = {sources};
  Runner runner(TheCompiler(), renderer);
  return runner.Run(suite, nullptr);
}

// A copy of the project's shaders in a scratch folder (made on first use), with one file's
// text replaced; edits accumulate.
void CopyShadersWithEdit(const TempFolder& folder, const std::string& file, const std::string& from,
                         const std::string& to) {
  for (const auto& entry : fs::directory_iterator(kProject / "shaders")) {
    const fs::path copy = folder.root() / entry.path().filename();
    if (entry.is_regular_file() && !fs::exists(copy)) fs::copy_file(entry.path(), copy);
  }
  std::string text = ReadFile(folder.root() / file);
  const size_t at = text.find(from);
  ASSERT_NE(at, std::string::npos) << "'" << from << "' not in " << file;
  text.replace(at, from.size(), to);
  folder.Write(file, text);
}

// A case file (relative to cases/) and a renderer name.
class LectureCase : public ::testing::TestWithParam<std::tuple<fs::path, std::string>> {
 protected:
  void SetUp() override {
    renderer_ = testing::RendererForTest(std::get<1>(GetParam()));
    if (renderer_ == nullptr) GTEST_SKIP() << std::get<1>(GetParam()) << " is not available";
  }
  Renderer* renderer_ = nullptr;
};

// Passes, or fails as its case file expects ([expect] xfail: the lecture's defects).
TEST_P(LectureCase, EveryCaseOfTheFileMeetsItsExpectation) {
  const RunResult run = RunCaseFile(*renderer_, std::get<0>(GetParam()), kProject / "shaders");
  ASSERT_FALSE(run.cases.empty());
  for (const CaseResult& result : run.cases) {
    EXPECT_TRUE(result.status == CaseStatus::kPass || result.status == CaseStatus::kXfail)
        << result.id << ": " << result.message
        << (result.comparison ? " max error " + std::to_string(result.comparison->max_abs_error) +
                                    ", over " + std::to_string(result.comparison->over_tolerance)
                              : "");
    if (result.comparison) {
      EXPECT_GT(result.comparison->compared, 0) << result.id;
    }
  }
}

std::vector<fs::path> CaseFiles() {
  std::vector<fs::path> files;
  for (const auto& entry : fs::recursive_directory_iterator(kProject / "cases")) {
    if (entry.path().extension() == ".toml" && entry.path() != kProject / "cases" / kRubricFile) {
      files.push_back(fs::relative(entry.path(), kProject / "cases"));
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::string TestName(const ::testing::TestParamInfo<LectureCase::ParamType>& info) {
  return testing::TestNamePart(fs::path(std::get<0>(info.param)).replace_extension().string() +
                               "_" + std::get<1>(info.param));
}

INSTANTIATE_TEST_SUITE_P(Cases, LectureCase,
                         ::testing::Combine(::testing::ValuesIn(CaseFiles()),
                                            ::testing::ValuesIn(testing::RendererNames())),
                         TestName);

// A wrong shader on each renderer.
class WrongShader : public testing::RendererTest {};

INSTANTIATE_TEST_SUITE_P(Renderers, WrongShader, ::testing::ValuesIn(testing::RendererNames()),
                         testing::RendererParamName);

TEST_P(WrongShader, DirectionalWithoutClampedDiffuseFailsBackLitCases) {
  const TempFolder folder;
  CopyShadersWithEdit(folder, "directional.frag", "max(0.0, dot(Normal, LightDirection))",
                      "dot(Normal, LightDirection)");
  const RunResult run = RunCaseFile(renderer(), "directional/backlit.toml", folder.root());
  ASSERT_EQ(run.cases.size(), 1u);
  EXPECT_EQ(run.cases[0].status, CaseStatus::kFail);
  ASSERT_TRUE(run.cases[0].comparison);
  EXPECT_GT(run.cases[0].comparison->fraction_over, 0.5);
  // The failing case keeps its images for the report.
  EXPECT_EQ(run.cases[0].actual.size(), run.cases[0].expected.size());
}

TEST_P(WrongShader, DirectionalWithoutClampedDiffusePassesFullyLitCase) {
  // Where N.L > 0 everywhere, the clamp changes nothing: the case cannot tell them apart.
  const TempFolder folder;
  CopyShadersWithEdit(folder, "directional.frag", "max(0.0, dot(Normal, LightDirection))",
                      "dot(Normal, LightDirection)");
  const RunResult run = RunCaseFile(renderer(), "directional/head_on.toml", folder.root());
  ASSERT_EQ(run.cases.size(), 1u);
  EXPECT_EQ(run.cases[0].status, CaseStatus::kPass);
}

TEST_P(WrongShader, SpecularWithoutStrengthFailsHighlights) {
  const TempFolder folder;
  CopyShadersWithEdit(folder, "directional.frag", "specular * Strength", "specular");
  const RunResult run = RunCaseFile(renderer(), "directional/overexposed.toml", folder.root());
  ASSERT_EQ(run.cases.size(), 1u);
  EXPECT_EQ(run.cases[0].status, CaseStatus::kFail);
}

TEST_P(WrongShader, AmbientWithoutSaturationFailsOverexposedCase) {
  const TempFolder folder;
  CopyShadersWithEdit(folder, "ambient.frag", "min(Color * scatteredLight, vec4(1.0))",
                      "Color * scatteredLight");
  const RunResult run = RunCaseFile(renderer(), "ambient/overexposed.toml", folder.root());
  ASSERT_EQ(run.cases.size(), 1u);
  EXPECT_EQ(run.cases[0].status, CaseStatus::kFail);
}

TEST_P(WrongShader, SyntaxErrorIsAnErrorWithItsLine) {
  const TempFolder folder;
  CopyShadersWithEdit(folder, "directional.frag",
                      "float diffuse = max(0.0, dot(Normal, LightDirection));",
                      "float diffuse = max(0.0, dot(Normal, LightDirection))");
  const RunResult run = RunCaseFile(renderer(), "directional/head_on.toml", folder.root());
  ASSERT_EQ(run.cases.size(), 1u);
  EXPECT_EQ(run.cases[0].status, CaseStatus::kError);
  // The statement missing its ';' is on line 27; glslang reports the next token, on line 29.
  EXPECT_THAT(run.cases[0].message,
              HasSubstr((folder.root() / "directional.frag").string() + ":29: error: "));
  EXPECT_FALSE(run.cases[0].comparison);
}

TEST_P(WrongShader, UnboundUniformOfTheBindingsOwnShaderIsAnErrorNamingIt) {
  // The edited copy is the binding's own shader (its binding file beside it): a suite author's
  // error, not a submission's addition.
  const TempFolder folder;
  CopyShadersWithEdit(folder, "directional.frag", "uniform float Strength;",
                      "uniform float Strength;\nuniform float Extra;");
  CopyShadersWithEdit(folder, "directional.frag", "* Strength;", "* Strength * Extra;");
  const RunResult run =
      RunCaseFile(renderer(), "directional/head_on.toml", folder.root(), folder.root());
  ASSERT_EQ(run.cases.size(), 1u);
  EXPECT_EQ(run.cases[0].status, CaseStatus::kError);
  EXPECT_EQ(run.cases[0].message,
            (folder.root() / "directional.toml").string() +
                ": uniform 'Extra' (float) has no value: bind it in [uniforms], set it in the "
                "case's [uniforms], or give it an initialiser in the shader");
}

TEST_P(WrongShader, UniformBeyondTheBindingsOwnShaderIsZeroAsInGl) {
  // The same uniform in a shader run against the project's binding: GL's default, 0, makes the
  // specular term vanish, and the highlight case fails on its pixels instead of erring.
  const TempFolder folder;
  CopyShadersWithEdit(folder, "directional.frag", "uniform float Strength;",
                      "uniform float Strength;\nuniform float Extra;");
  CopyShadersWithEdit(folder, "directional.frag", "* Strength;", "* Strength * Extra;");
  const RunResult run = RunCaseFile(renderer(), "directional/head_on.toml", folder.root());
  ASSERT_EQ(run.cases.size(), 1u);
  EXPECT_EQ(run.cases[0].status, CaseStatus::kFail) << run.cases[0].message;
  ASSERT_TRUE(run.cases[0].comparison);
  EXPECT_GT(run.cases[0].comparison->over_tolerance, 0);
}

}  // namespace
}  // namespace shadecheck
