// The lecture's own defects: each defect case fails as expected with the lecture's shaders
// (xfail), and passes with the corrected variant under shaders/fixed/.
#include <filesystem>

#include <gtest/gtest.h>

#include "harness/runner/runner.h"
#include "tests/support/gl_session.h"

namespace shadecheck {
namespace {

namespace fs = std::filesystem;

const fs::path kProject = SHADECHECK_SOURCE_DIR;

// Defect 6 is the slide's claim about GL, not a shader's: no shader can choose the provoking
// vertex, so it has no fixed variant (cases/flat/first_vertex.toml shows the set-up that fixes it).
const fs::path kSetUpDefect = "defects/flat_first_vertex.toml";

std::vector<fs::path> DefectFiles() {
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(kProject / "cases" / "defects")) {
    if (entry.path().extension() == ".toml") {
      files.push_back(fs::relative(entry.path(), kProject / "cases"));
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

RunResult RunDefect(Renderer& renderer, const fs::path& file, const fs::path& sources,
                    std::vector<fs::path> fallbacks) {
  auto bindings = LoadBindings(kProject / "shaders");
  EXPECT_TRUE(bindings) << bindings.error().message;
  auto cases = LoadCaseFile(kProject / "cases" / file, kProject / "cases", *bindings);
  EXPECT_TRUE(cases) << cases.error().message;
  fallbacks.insert(fallbacks.begin(), sources);
  Suite suite;
  suite.bindings = *bindings;
  suite.cases = *cases;
  suite.source_folders = std::move(fallbacks);
  Runner runner(testing::TheCompiler(), renderer);
  return runner.Run(suite, nullptr);
}

// A defect case file and a renderer name.
class DefectCase : public ::testing::TestWithParam<std::tuple<fs::path, std::string>> {
 protected:
  void SetUp() override {
    renderer_ = testing::RendererForTest(std::get<1>(GetParam()));
    if (renderer_ == nullptr) GTEST_SKIP() << std::get<1>(GetParam()) << " is not available";
  }
  const fs::path& file() const { return std::get<0>(GetParam()); }
  Renderer* renderer_ = nullptr;
};

std::string TestName(const ::testing::TestParamInfo<DefectCase::ParamType>& info) {
  return fs::path(std::get<0>(info.param)).stem().string() + "_" + std::get<1>(info.param);
}

TEST_P(DefectCase, LectureShaderFailsAsExpected) {
  const RunResult run = RunDefect(*renderer_, file(), kProject / "shaders", {});
  ASSERT_FALSE(run.cases.empty());
  for (const CaseResult& result : run.cases) {
    EXPECT_EQ(result.status, CaseStatus::kXfail) << result.id << ": " << result.message;
    ASSERT_TRUE(result.comparison) << result.id << ": " << result.message;
    EXPECT_GT(result.comparison->over_tolerance, 0) << result.id;
  }
}

TEST_P(DefectCase, FixedShaderPasses) {
  if (file() == kSetUpDefect) GTEST_SKIP() << "a set-up defect: no shader fixes it";
  const RunResult run =
      RunDefect(*renderer_, file(), kProject / "shaders" / "fixed", {kProject / "shaders"});
  ASSERT_FALSE(run.cases.empty());
  for (const CaseResult& result : run.cases) {
    ASSERT_TRUE(result.comparison) << result.id << ": " << result.message;
    EXPECT_TRUE(result.comparison->passed)
        << result.id << ": max error " << result.comparison->max_abs_error;
  }
}

INSTANTIATE_TEST_SUITE_P(Lecture, DefectCase,
                         ::testing::Combine(::testing::ValuesIn(DefectFiles()),
                                            ::testing::ValuesIn(testing::RendererNames())),
                         TestName);

TEST(DefectCase, SetUpDefectIsFixedByTheProvokingVertexConvention) {
  // The same scene with glProvokingVertex(GL_FIRST_VERTEX_CONVENTION), as the slide assumes.
  const RunResult run =
      RunDefect(testing::TheRenderer(), "flat/first_vertex.toml", kProject / "shaders", {});
  ASSERT_EQ(run.cases.size(), 1u);
  EXPECT_EQ(run.cases[0].status, CaseStatus::kPass) << run.cases[0].message;
}

}  // namespace
}  // namespace shadecheck
