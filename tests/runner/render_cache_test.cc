// Runner::set_render_cache: a case run again with another reference formula takes the images it
// drew before instead of drawing again, and is judged exactly as a fresh draw judges it.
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

TEST(RenderCache, ARerunWithOtherCorrectionsDrawsNothingAndIsJudgedTheSame) {
  const Suite suite = DirectionalSuite();
  ASSERT_EQ(suite.cases.size(), 2U);
  const Suite altered = Corrected(suite, reference::Correction::kGateSpecular);

  CountingRenderer fresh_renderer(testing::TheRenderer());
  Runner fresh(testing::TheCompiler(), fresh_renderer);
  const RunResult expected = fresh.Run(altered, nullptr);
  EXPECT_EQ(fresh_renderer.renders, 2);

  CountingRenderer renderer(testing::TheRenderer());
  Runner cached(testing::TheCompiler(), renderer);
  cached.set_render_cache(std::size_t{1} << 20);
  cached.Run(suite, nullptr);
  EXPECT_EQ(renderer.renders, 2);
  const RunResult rerun = cached.Run(altered, nullptr);
  EXPECT_EQ(renderer.renders, 2);  // both images from the cache
  ASSERT_EQ(rerun.cases.size(), 2U);
  for (std::size_t i = 0; i < 2; ++i) {
    SCOPED_TRACE(rerun.cases[i].id);
    ExpectSameOutcome(rerun.cases[i], expected.cases[i]);
    EXPECT_EQ(rerun.cases[i].times.render.count(), 0);
  }
}

TEST(RenderCache, IsOffByDefaultAndKeepsNoMoreThanItsBytes) {
  const Suite suite = DirectionalSuite();
  CountingRenderer renderer(testing::TheRenderer());
  Runner uncached(testing::TheCompiler(), renderer);
  uncached.Run(suite, nullptr);
  uncached.Run(suite, nullptr);
  EXPECT_EQ(renderer.renders, 4);

  // Room for one 64 x 64 RGBA float image (64 KB), not two: the second case drops the first.
  CountingRenderer small_renderer(testing::TheRenderer());
  Runner small(testing::TheCompiler(), small_renderer);
  small.set_render_cache(64 * 64 * 4 * sizeof(float));
  small.Run(suite, nullptr);
  EXPECT_EQ(small_renderer.renders, 2);
  small.Run(suite, nullptr);  // head_on was dropped for backlit: drawn again, dropping backlit
  EXPECT_EQ(small_renderer.renders, 4);
}

}  // namespace
}  // namespace shadecheck
