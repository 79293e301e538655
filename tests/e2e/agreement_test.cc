// The two GL back ends and the two compile paths agree on the lecture suite: OSMesa and EGL
// images bit for bit (one llvmpipe under both), glslang's SPIR-V and Mesa's GLSL compiler on
// every pixel's verdict (`run --frontend both`).
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include <gtest/gtest.h>

#include "harness/runner/runner.h"
#include "tests/support/gl_session.h"
#include "tests/support/project_suite.h"

namespace shadecheck {
namespace {

namespace fs = std::filesystem;

const fs::path kProject = SHADECHECK_SOURCE_DIR;

Suite LectureSuite() { return testing::ProjectSuite(); }

// Every case of the lecture suite on `renderer` through `frontends`, images kept.
RunResult RunLecture(Renderer& renderer, std::vector<Frontend> frontends) {
  Runner runner(testing::TheCompiler(), renderer);
  runner.set_keep_images(true);
  runner.set_frontends(std::move(frontends));
  return runner.Run(LectureSuite(), nullptr);
}

// How many floats apart two finite floats of one sign are (0 when equal).
std::int64_t UlpDistance(float a, float b) {
  std::int32_t ia = 0, ib = 0;
  std::memcpy(&ia, &a, sizeof a);
  std::memcpy(&ib, &b, sizeof b);
  return std::abs(static_cast<std::int64_t>(ia) - static_cast<std::int64_t>(ib));
}

// Pixels (not channels) whose four floats differ in any bit.
std::int64_t DifferingPixels(const std::vector<float>& a, const std::vector<float>& b) {
  if (a.size() != b.size()) return -1;
  std::int64_t differing = 0;
  for (size_t i = 0; i < a.size(); i += 4) {
    if (std::memcmp(&a[i], &b[i], 4 * sizeof(float)) != 0) ++differing;
  }
  return differing;
}

TEST(RendererAgreement, OsMesaAndEglImagesAreBitIdenticalOnEveryLectureCase) {
  Renderer* egl = testing::RendererForTest("egl");
  if (egl == nullptr) GTEST_SKIP() << "EGL cannot create a context here";
  const RunResult osmesa_run = RunLecture(testing::TheRenderer(), {Frontend::kSpirv});
  const RunResult egl_run = RunLecture(*egl, {Frontend::kSpirv});
  ASSERT_EQ(osmesa_run.cases.size(), egl_run.cases.size());
  ASSERT_FALSE(osmesa_run.cases.empty());
  for (size_t i = 0; i < osmesa_run.cases.size(); ++i) {
    const CaseResult& a = osmesa_run.cases[i];
    const CaseResult& b = egl_run.cases[i];
    ASSERT_EQ(a.id, b.id);
    EXPECT_EQ(a.status, b.status) << a.id;
    ASSERT_FALSE(a.actual.empty()) << a.id << ": " << a.message;
    EXPECT_EQ(DifferingPixels(a.actual, b.actual), 0) << a.id;
  }
}

class FrontendAgreement : public testing::RendererTest {};

INSTANTIATE_TEST_SUITE_P(Renderers, FrontendAgreement,
                         ::testing::ValuesIn(testing::RendererNames()), testing::RendererParamName);

// `--frontend both` on the lecture suite: every case meets its expectation, none disagrees.
TEST_P(FrontendAgreement, BothFrontendsPassTheLectureSuiteWithoutDisagreement) {
  const RunResult run = RunLecture(renderer(), {Frontend::kSpirv, Frontend::kGlsl});
  ASSERT_FALSE(run.cases.empty());
  EXPECT_EQ(run.environment.frontend, "spirv+glsl");
  for (const CaseResult& result : run.cases) {
    EXPECT_TRUE(result.status == CaseStatus::kPass || result.status == CaseStatus::kXfail)
        << result.id << ": " << StatusName(result.status) << " " << result.message;
  }
}

// The GLSL front end alone gives every lecture case the same status as SPIR-V; how many images
// are bit-identical is printed (docs/renderers.md quotes it).
TEST_P(FrontendAgreement, GlslFrontendGivesTheSameStatusesAsSpirv) {
  const RunResult spirv = RunLecture(renderer(), {Frontend::kSpirv});
  const RunResult glsl = RunLecture(renderer(), {Frontend::kGlsl});
  ASSERT_EQ(spirv.cases.size(), glsl.cases.size());
  int identical = 0;
  std::int64_t differing_pixels = 0;
  std::int64_t max_ulps = 0;  // over channels of one sign
  double max_abs = 0.0;       // framebuffer units
  std::string worst_case;     // where max_abs is
  for (size_t i = 0; i < spirv.cases.size(); ++i) {
    const CaseResult& a = spirv.cases[i];
    const CaseResult& b = glsl.cases[i];
    EXPECT_EQ(a.status, b.status) << a.id;
    const std::int64_t differing = DifferingPixels(a.actual, b.actual);
    ASSERT_GE(differing, 0) << a.id;
    if (differing == 0) ++identical;
    differing_pixels += differing;
    for (size_t c = 0; c < a.actual.size(); ++c) {
      if (std::signbit(a.actual[c]) == std::signbit(b.actual[c])) {
        max_ulps = std::max(max_ulps, UlpDistance(a.actual[c], b.actual[c]));
      }
      const double abs = std::abs(static_cast<double>(a.actual[c]) - b.actual[c]);
      if (abs > max_abs) {
        max_abs = abs;
        worst_case = a.id;
      }
    }
  }
  std::printf(
      "%s: %d of %zu lecture cases render bit-identically through spirv and glsl; %lld pixels "
      "differ in all, by at most %lld ULPs in a channel and %.3g at most (%s)\n",
      GetParam().c_str(), identical, spirv.cases.size(), static_cast<long long>(differing_pixels),
      static_cast<long long>(max_ulps), max_abs, worst_case.c_str());
}

}  // namespace
}  // namespace shadecheck
