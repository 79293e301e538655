// CachingRenderer: a case run again with another reference formula takes the image drawn before
// instead of drawing again, and is judged exactly as a fresh draw judges it.
#include "harness/grade/render_cache.h"

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "harness/cases/case_file.h"
#include "harness/runner/runner.h"
#include "reference/correction.h"
#include "tests/support/gl_session.h"

namespace shadecheck {
namespace {

namespace fs = std::filesystem;

const fs::path kProject = SHADECHECK_SOURCE_DIR;

// Room for every image these tests draw.
constexpr std::size_t kRoomy = std::size_t{16} << 20;

// The real renderer, counting its draws.
class CountingRenderer final : public Renderer {
 public:
  explicit CountingRenderer(Renderer& inner) : inner_(inner) {}

  std::string name() const override { return inner_.name(); }
  std::string gl_renderer() const override { return inner_.gl_renderer(); }
  std::string gl_version() const override { return inner_.gl_version(); }
  Result<ProgramHandle> LoadProgram(const CompiledProgram& program, Frontend frontend) override {
    return inner_.LoadProgram(program, frontend);
  }
  void UnloadProgram(ProgramHandle program) override { inner_.UnloadProgram(program); }
  Result<std::vector<float>> Render(ProgramHandle program, const FrameSetup& frame,
                                    const std::vector<DrawCall>& draws) override {
    ++renders;
    return inner_.Render(program, frame, draws);
  }

  int renders = 0;

 private:
  Renderer& inner_;
};

// The lecture's directional cases head_on and backlit.
Suite DirectionalSuite() {
  auto bindings = LoadBindings(kProject / "shaders");
  EXPECT_TRUE(bindings) << bindings.error().message;
  Suite suite;
  suite.bindings = *bindings;
  for (const char* id : {"head_on", "backlit"}) {
    auto cases = LoadCaseFile(kProject / "cases" / "directional" / (std::string(id) + ".toml"),
                              kProject / "cases", *bindings);
    EXPECT_TRUE(cases) << cases.error().message;
    for (CaseSpec& spec : *cases) suite.cases.push_back(spec);
  }
  suite.source_folders = {kProject / "shaders"};
  return suite;
}

// `suite` with every case's reference corrected by `correction` (grade's fixed formulas do this).
Suite Corrected(Suite suite, reference::Correction correction) {
  for (CaseSpec& spec : suite.cases) spec.corrections.Set(correction);
  return suite;
}

void ExpectSameOutcome(const CaseResult& a, const CaseResult& b) {
  EXPECT_EQ(a.id, b.id);
  EXPECT_EQ(a.status, b.status);
  ASSERT_EQ(a.comparison.has_value(), b.comparison.has_value());
  if (!a.comparison) return;
  EXPECT_EQ(a.comparison->compared, b.comparison->compared);
  EXPECT_EQ(a.comparison->over_tolerance, b.comparison->over_tolerance);
  EXPECT_EQ(a.comparison->max_abs_error, b.comparison->max_abs_error);
}

TEST(CachingRenderer, ARerunWithOtherCorrectionsDrawsNothingAndIsJudgedTheSame) {
  const Suite suite = DirectionalSuite();
  ASSERT_EQ(suite.cases.size(), 2U);
  const Suite altered = Corrected(suite, reference::Correction::kGateSpecular);

  CountingRenderer fresh_renderer(testing::TheRenderer());
  Runner fresh(testing::TheCompiler(), fresh_renderer);
  const RunResult expected = fresh.Run(altered, nullptr);
  EXPECT_EQ(fresh_renderer.renders, 2);

  CountingRenderer counting(testing::TheRenderer());
  CachingRenderer cached(counting, kRoomy);
  Runner runner(testing::TheCompiler(), cached);
  runner.Run(suite, nullptr);
  EXPECT_EQ(counting.renders, 2);
  const RunResult rerun = runner.Run(altered, nullptr);
  EXPECT_EQ(counting.renders, 2);  // both images kept
  ASSERT_EQ(rerun.cases.size(), 2U);
  for (std::size_t i = 0; i < 2; ++i) {
    SCOPED_TRACE(rerun.cases[i].id);
    ExpectSameOutcome(rerun.cases[i], expected.cases[i]);
    EXPECT_EQ(rerun.cases[i].times.readback.count(), 0);  // no draw's times
  }
}

TEST(CachingRenderer, OtherInputsAreDrawnAgain) {
  Suite suite = DirectionalSuite();
  CountingRenderer counting(testing::TheRenderer());
  CachingRenderer cached(counting, kRoomy);
  Runner runner(testing::TheCompiler(), cached);
  runner.Run(suite, nullptr);
  suite.cases[0].scene.clear_color = glm::dvec4(0.25, 0.0, 0.0, 1.0);
  runner.Run(suite, nullptr);
  EXPECT_EQ(counting.renders, 3);  // head_on drawn again, backlit kept
}

TEST(CachingRenderer, KeepsNothingWithoutBytesAndNoMoreThanItsBytes) {
  const Suite suite = DirectionalSuite();
  CountingRenderer counting(testing::TheRenderer());
  CachingRenderer uncached(counting, 0);
  Runner runner(testing::TheCompiler(), uncached);
  runner.Run(suite, nullptr);
  runner.Run(suite, nullptr);
  EXPECT_EQ(counting.renders, 4);
  EXPECT_EQ(uncached.kept_bytes(), 0U);

  std::size_t both = 0;  // the bytes of both cases' images and keys
  {
    CachingRenderer roomy(testing::TheRenderer(), kRoomy);
    Runner measuring(testing::TheCompiler(), roomy);
    measuring.Run(suite, nullptr);
    both = roomy.kept_bytes();
  }
  // Room for either case's image, not both: the second case drops the first.
  CountingRenderer small_counting(testing::TheRenderer());
  CachingRenderer small(small_counting, both - 1);
  Runner small_runner(testing::TheCompiler(), small);
  small_runner.Run(suite, nullptr);
  EXPECT_EQ(small_counting.renders, 2);
  EXPECT_LE(small.kept_bytes(), both - 1);
  small_runner.Run(suite, nullptr);  // head_on was dropped for backlit: drawn again, dropping it
  EXPECT_EQ(small_counting.renders, 4);
}

TEST(CachingRenderer, UnloadingAProgramForgetsItsImages) {
  const Suite suite = DirectionalSuite();
  CountingRenderer counting(testing::TheRenderer());
  CachingRenderer cached(counting, kRoomy);
  Runner runner(testing::TheCompiler(), cached);
  runner.Run(suite, nullptr);
  EXPECT_GT(cached.kept_bytes(), 0U);
  runner.DropPrograms();
  EXPECT_EQ(cached.kept_bytes(), 0U);
  runner.Run(suite, nullptr);
  EXPECT_EQ(counting.renders, 4);
}

}  // namespace
}  // namespace shadecheck
