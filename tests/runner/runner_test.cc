// Runner logic: the reference it builds for a case; and what needs a renderer's misbehaviour,
// through a decorator around the real OSMesa renderer that changes what one front end draws, so
// that a disagreement is known to exist.
#include "harness/runner/runner.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/support/gl_session.h"

namespace shadecheck {
namespace {

namespace fs = std::filesystem;
using ::testing::StartsWith;

const fs::path kProject = SHADECHECK_SOURCE_DIR;
// The image width of cases/ambient/basic.toml (the default).
constexpr size_t kWidth = 64;

// Draws with `inner`, then for programs loaded through `perturbed` adds `delta` to the red
// channel of every pixel whose index is in `pixels`.
class PerturbingRenderer final : public Renderer {
 public:
  PerturbingRenderer(Renderer& inner, Frontend perturbed, std::vector<size_t> pixels, float delta)
      : inner_(inner), perturbed_(perturbed), pixels_(std::move(pixels)), delta_(delta) {}

  std::string name() const override { return "perturbing " + inner_.name(); }
  std::string gl_renderer() const override { return inner_.gl_renderer(); }
  std::string gl_version() const override { return inner_.gl_version(); }
  Result<ProgramHandle> LoadProgram(const CompiledProgram& program, Frontend frontend) override {
    auto handle = inner_.LoadProgram(program, frontend);
    if (handle && frontend == perturbed_) perturbed_handles_.push_back(*handle);
    return handle;
  }
  void UnloadProgram(ProgramHandle program) override { inner_.UnloadProgram(program); }
  Result<std::vector<float>> Render(ProgramHandle program, const FrameSetup& frame,
                                    const std::vector<DrawCall>& draws) override {
    auto pixels = inner_.Render(program, frame, draws);
    if (!pixels || std::find(perturbed_handles_.begin(), perturbed_handles_.end(), program) ==
                       perturbed_handles_.end()) {
      return pixels;
    }
    for (const size_t i : pixels_) (*pixels)[i * 4] += delta_;
    return pixels;
  }

 private:
  Renderer& inner_;
  Frontend perturbed_;
  std::vector<size_t> pixels_;
  float delta_;
  std::vector<ProgramHandle> perturbed_handles_;
};

// The suite of the one case of cases/ambient/basic.toml (a passing lecture case).
Suite AmbientSuite() {
  auto bindings = LoadBindings(kProject / "shaders");
  EXPECT_TRUE(bindings) << bindings.error().message;
  auto cases =
      LoadCaseFile(kProject / "cases" / "ambient" / "basic.toml", kProject / "cases", *bindings);
  EXPECT_TRUE(cases) << cases.error().message;
  Suite suite;
  suite.bindings = *bindings;
  suite.cases = *cases;
  suite.source_folders = {kProject / "shaders"};
  return suite;
}

// The one case of cases/ambient/basic.toml, on `renderer`.
RunResult RunAmbient(Renderer& renderer, std::vector<Frontend> frontends) {
  const Suite suite = AmbientSuite();
  Runner runner(testing::TheCompiler(), renderer);
  runner.set_frontends(std::move(frontends));
  return runner.Run(suite, nullptr);
}

TEST(RunnerReference, IsTheReferenceTheRunJudgesBy) {
  const Suite suite = AmbientSuite();
  ASSERT_EQ(suite.cases.size(), 1u);
  const CaseSpec& spec = suite.cases[0];
  Runner runner(testing::TheCompiler(), testing::TheRenderer());
  runner.set_keep_images(true);
  const RunResult run = runner.Run(suite, nullptr);
  ASSERT_EQ(run.cases.size(), 1u);
  ASSERT_EQ(run.cases[0].status, CaseStatus::kPass) << run.cases[0].message;
  auto case_reference = runner.Reference(suite, spec);
  ASSERT_TRUE(case_reference) << case_reference.error().message;
  EXPECT_EQ(case_reference->effects, run.cases[0].effects);
  auto drawn = DrawCaseReference(*case_reference, spec);
  ASSERT_TRUE(drawn) << drawn.error().message;
  ASSERT_EQ(drawn->rgba.size() * 4, run.cases[0].expected.size());
  for (std::size_t i = 0; i < drawn->rgba.size(); ++i) {
    for (int c = 0; c < 4; ++c) {
      ASSERT_EQ(static_cast<float>(drawn->rgba[i][c]), run.cases[0].expected[i * 4 + c]) << i;
    }
  }
}

TEST(RunnerReference, FailsAsTheRunFailsAnUnknownShader) {
  Suite suite = AmbientSuite();
  CaseSpec spec = suite.cases.at(0);
  spec.shader = "nonesuch";
  Runner runner(testing::TheCompiler(), testing::TheRenderer());
  auto case_reference = runner.Reference(suite, spec);
  ASSERT_FALSE(case_reference);
  EXPECT_EQ(case_reference.error().message, spec.path + ": unknown shader 'nonesuch'");
}

TEST(RunnerFrontends, DifferenceOutsideTheBandInOneFrontendIsADisagreement) {
  const RunResult plain = RunAmbient(testing::TheRenderer(), {Frontend::kSpirv});
  ASSERT_EQ(plain.cases.size(), 1u);
  ASSERT_EQ(plain.cases[0].status, CaseStatus::kPass) << plain.cases[0].message;
  // Pixels (3, 0) and (5, 2) of the GLSL image, in the clear colour's border, pushed a unit off.
  PerturbingRenderer perturbing(testing::TheRenderer(), Frontend::kGlsl, {3, 2 * kWidth + 5}, 1.0f);
  const RunResult run = RunAmbient(perturbing, {Frontend::kSpirv, Frontend::kGlsl});
  ASSERT_EQ(run.cases.size(), 1u);
  EXPECT_EQ(run.cases[0].status, CaseStatus::kDisagree);
  EXPECT_EQ(run.cases[0].message, "spirv and glsl disagree at 2 pixels: (3, 0) (5, 2)");
  // The verdict's comparison is the first front end's: it passed.
  ASSERT_TRUE(run.cases[0].comparison);
  EXPECT_TRUE(run.cases[0].comparison->passed);
  EXPECT_FALSE(run.cases[0].actual.empty());  // images kept, as for a failure
}

TEST(RunnerFrontends, SameImagesAgree) {
  PerturbingRenderer unchanged(testing::TheRenderer(), Frontend::kGlsl, {}, 0.0f);
  const RunResult run = RunAmbient(unchanged, {Frontend::kSpirv, Frontend::kGlsl});
  ASSERT_EQ(run.cases.size(), 1u);
  EXPECT_EQ(run.cases[0].status, CaseStatus::kPass) << run.cases[0].message;
}

TEST(RunnerFrontends, FirstFrontendFailingAloneIsADisagreementToo) {
  PerturbingRenderer perturbing(testing::TheRenderer(), Frontend::kSpirv, {0}, -1.0f);
  const RunResult run = RunAmbient(perturbing, {Frontend::kSpirv, Frontend::kGlsl});
  ASSERT_EQ(run.cases.size(), 1u);
  EXPECT_EQ(run.cases[0].status, CaseStatus::kDisagree);
  EXPECT_THAT(run.cases[0].message, StartsWith("spirv and glsl disagree at 1 pixel: (0, 0)"));
}

}  // namespace
}  // namespace shadecheck
