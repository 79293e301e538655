// End to end through real glslang and OSMesa: the lecture cases pass, wrong shaders do not.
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
using testing::TheRenderer;

std::string ReadFile(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// The project's cases of `file` (relative to cases/), run on shader sources from `sources`.
RunResult RunCaseFile(const fs::path& file, const fs::path& sources) {
  auto bindings = LoadBindings(kProject / "shaders");
  EXPECT_TRUE(bindings) << bindings.error().message;
  auto cases = LoadCaseFile(kProject / "cases" / file, kProject / "cases", *bindings);
  EXPECT_TRUE(cases) << cases.error().message;
  Suite suite{*bindings, sources, {}, *cases};
  Runner runner(TheCompiler(), TheRenderer());
  return runner.Run(suite, nullptr);
}

// A copy of the project's shaders in a scratch folder (made on first use), with one file's
// text replaced; edits accumulate.
void CopyShadersWithEdit(const TempFolder& folder, const std::string& file,
                         const std::string& from, const std::string& to) {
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

class LectureCase : public ::testing::TestWithParam<fs::path> {};

// Passes, or fails as its case file expects ([expect] xfail: the lecture's defects).
TEST_P(LectureCase, EveryCaseOfTheFileMeetsItsExpectation) {
  const RunResult run = RunCaseFile(GetParam(), kProject / "shaders");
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

std::string TestName(const ::testing::TestParamInfo<fs::path>& info) {
  std::string name = fs::path(info.param).replace_extension().string();
  for (char& c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  return name;
}

INSTANTIATE_TEST_SUITE_P(Cases, LectureCase, ::testing::ValuesIn(CaseFiles()), TestName);

TEST(WrongShader, DirectionalWithoutClampedDiffuseFailsBackLitCases) {
  const TempFolder folder;
  CopyShadersWithEdit(folder, "directional.frag", "max(0.0, dot(Normal, LightDirection))",
                      "dot(Normal, LightDirection)");
  const RunResult run = RunCaseFile("directional/backlit.toml", folder.root());
  ASSERT_EQ(run.cases.size(), 1u);
  EXPECT_EQ(run.cases[0].status, CaseStatus::kFail);
  ASSERT_TRUE(run.cases[0].comparison);
  EXPECT_GT(run.cases[0].comparison->fraction_over, 0.5);
  // The failing case keeps its images for the report.
  EXPECT_EQ(run.cases[0].actual.size(), run.cases[0].expected.size());
}

TEST(WrongShader, DirectionalWithoutClampedDiffusePassesFullyLitCase) {
  // Where N.L > 0 everywhere, the clamp changes nothing: the case cannot tell them apart.
  const TempFolder folder;
  CopyShadersWithEdit(folder, "directional.frag", "max(0.0, dot(Normal, LightDirection))",
                      "dot(Normal, LightDirection)");
  const RunResult run = RunCaseFile("directional/head_on.toml", folder.root());
  ASSERT_EQ(run.cases.size(), 1u);
  EXPECT_EQ(run.cases[0].status, CaseStatus::kPass);
}

TEST(WrongShader, SpecularWithoutStrengthFailsHighlights) {
  const TempFolder folder;
  CopyShadersWithEdit(folder, "directional.frag", "specular * Strength", "specular");
  const RunResult run = RunCaseFile("directional/overexposed.toml", folder.root());
  ASSERT_EQ(run.cases.size(), 1u);
  EXPECT_EQ(run.cases[0].status, CaseStatus::kFail);
}

TEST(WrongShader, AmbientWithoutSaturationFailsOverexposedCase) {
  const TempFolder folder;
  CopyShadersWithEdit(folder, "ambient.frag", "min(Color * scatteredLight, vec4(1.0))",
                      "Color * scatteredLight");
  const RunResult run = RunCaseFile("ambient/overexposed.toml", folder.root());
  ASSERT_EQ(run.cases.size(), 1u);
  EXPECT_EQ(run.cases[0].status, CaseStatus::kFail);
}

TEST(WrongShader, SyntaxErrorIsAnErrorWithItsLine) {
  const TempFolder folder;
  CopyShadersWithEdit(folder, "directional.frag", "float diffuse = max(0.0, dot(Normal, LightDirection));",
                      "float diffuse = max(0.0, dot(Normal, LightDirection))");
  const RunResult run = RunCaseFile("directional/head_on.toml", folder.root());
  ASSERT_EQ(run.cases.size(), 1u);
  EXPECT_EQ(run.cases[0].status, CaseStatus::kError);
  // The statement missing its ';' is on line 27; glslang reports the next token, on line 29.
  EXPECT_THAT(run.cases[0].message,
              HasSubstr((folder.root() / "directional.frag").string() + ":29: error: "));
  EXPECT_FALSE(run.cases[0].comparison);
}

TEST(WrongShader, MissingUniformValueIsAnErrorNamingIt) {
  const TempFolder folder;
  CopyShadersWithEdit(folder, "directional.frag", "uniform float Strength;",
                      "uniform float Strength;\nuniform float Extra;");
  CopyShadersWithEdit(folder, "directional.frag", "* Strength;", "* Strength * Extra;");
  const RunResult run = RunCaseFile("directional/head_on.toml", folder.root());
  ASSERT_EQ(run.cases.size(), 1u);
  EXPECT_EQ(run.cases[0].status, CaseStatus::kError);
  EXPECT_THAT(run.cases[0].message, HasSubstr("uniform 'Extra' (float) has no value"));
}

}  // namespace
}  // namespace shadecheck
