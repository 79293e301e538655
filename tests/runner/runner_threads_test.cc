// The runner's stage times and its reference threads, through real glslang and OSMesa.
#include "harness/runner/runner.h"

#include <cstring>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "harness/cases/binding.h"
#include "harness/cases/case_file.h"
#include "tests/support/gl_session.h"

namespace shadecheck {
namespace {

namespace fs = std::filesystem;
using Duration = StageTimes::Duration;
using testing::TheCompiler;
using testing::TheRenderer;

const fs::path kProject = SHADECHECK_SOURCE_DIR;

// Cases of several project files: two shaders, a sweep, an xfail and a multi-object case.
Suite TestSuite() {
  auto bindings = LoadBindings(kProject / "shaders");
  EXPECT_TRUE(bindings) << bindings.error().message;
  Suite suite;
  suite.bindings = *bindings;
  suite.source_folders = {kProject / "shaders"};
  for (const char* file :
       {"directional/elevation.toml", "defects/directional_ungated_specular.toml",
        "depth/intersecting.toml", "ambient/levels.toml"}) {
    auto cases = LoadCaseFile(kProject / "cases" / file, kProject / "cases", *bindings);
    EXPECT_TRUE(cases) << cases.error().message;
    if (cases) suite.cases.insert(suite.cases.end(), cases->begin(), cases->end());
  }
  return suite;
}

RunResult RunWithThreads(const Suite& suite, int threads) {
  Runner runner(TheCompiler(), TheRenderer());
  runner.set_threads(threads);
  return runner.Run(suite, nullptr);
}

TEST(RunnerTimes, EveryStageIsMeasuredAndTheTotalsAreTheCasesSums) {
  const Suite suite = TestSuite();
  const RunResult run = RunWithThreads(suite, 1);
  ASSERT_EQ(run.cases.size(), suite.cases.size());
  StageTimes sum;
  for (const CaseResult& result : run.cases) {
    ASSERT_NE(result.status, CaseStatus::kError) << result.id << ": " << result.message;
    const StageTimes& t = result.times;
    EXPECT_GT(t.render, Duration::zero()) << result.id;
    EXPECT_GT(t.readback, Duration::zero()) << result.id;
    EXPECT_GT(t.reference, Duration::zero()) << result.id;
    EXPECT_GT(t.compare, Duration::zero()) << result.id;
    EXPECT_GE(t.setup, Duration::zero()) << result.id;
    EXPECT_GE(t.report, Duration::zero()) << result.id;
    EXPECT_EQ(t.Sum(),
              t.compile + t.setup + t.render + t.readback + t.reference + t.compare + t.report);
    sum += t;
  }
  EXPECT_EQ(run.totals.Sum(), sum.Sum());
  EXPECT_EQ(run.totals.reference, sum.reference);
  // One thread: the stages run one after another inside Run, so they cannot exceed its wall time.
  EXPECT_LE(run.totals.Sum(), run.wall);
  EXPECT_EQ(run.threads, 1);
}

TEST(RunnerTimes, CompileIsChargedToTheFirstCaseOfEachProgramOnly) {
  const Suite suite = TestSuite();
  const RunResult run = RunWithThreads(suite, 1);
  std::set<std::string> seen;
  for (const CaseResult& result : run.cases) {
    if (seen.insert(result.shader).second) {
      EXPECT_GT(result.times.compile, Duration::zero()) << result.id;
    } else {
      EXPECT_EQ(result.times.compile, Duration::zero()) << result.id;
    }
  }
}

// Everything a verdict consists of, for comparing runs.
void ExpectSameVerdicts(const RunResult& a, const RunResult& b) {
  ASSERT_EQ(a.cases.size(), b.cases.size());
  for (std::size_t i = 0; i < a.cases.size(); ++i) {
    const CaseResult& x = a.cases[i];
    const CaseResult& y = b.cases[i];
    EXPECT_EQ(x.id, y.id);
    EXPECT_EQ(x.status, y.status) << x.id;
    EXPECT_EQ(x.message, y.message) << x.id;
    ASSERT_EQ(x.comparison.has_value(), y.comparison.has_value()) << x.id;
    if (!x.comparison) continue;
    EXPECT_EQ(x.comparison->compared, y.comparison->compared) << x.id;
    EXPECT_EQ(x.comparison->over_tolerance, y.comparison->over_tolerance) << x.id;
    EXPECT_EQ(x.comparison->ambiguous, y.comparison->ambiguous) << x.id;
    EXPECT_EQ(x.comparison->undefined, y.comparison->undefined) << x.id;
    EXPECT_EQ(x.comparison->max_abs_error, y.comparison->max_abs_error) << x.id;
    EXPECT_EQ(x.comparison->band_median, y.comparison->band_median) << x.id;
    EXPECT_EQ(x.comparison->worst.margin, y.comparison->worst.margin) << x.id;
    // Bit for bit: excluded pixels are NaN, which compares unequal to itself.
    const std::vector<float>& ex = x.comparison->error_map;
    const std::vector<float>& ey = y.comparison->error_map;
    ASSERT_EQ(ex.size(), ey.size()) << x.id;
    EXPECT_EQ(std::memcmp(ex.data(), ey.data(), ex.size() * sizeof(float)), 0) << x.id;
    EXPECT_EQ(x.expected, y.expected) << x.id;
  }
}

TEST(RunnerThreads, VerdictsDoNotDependOnTheThreadCount) {
  const Suite suite = TestSuite();
  const RunResult one = RunWithThreads(suite, 1);
  bool some_xfail = false;
  for (const CaseResult& result : one.cases) some_xfail |= result.status == CaseStatus::kXfail;
  ASSERT_TRUE(some_xfail) << "the suite should hold a failing comparison too";
  for (int threads : {2, 3, 5}) {
    SCOPED_TRACE("threads " + std::to_string(threads));
    const RunResult many = RunWithThreads(suite, threads);
    EXPECT_EQ(many.threads, threads);
    ExpectSameVerdicts(one, many);
  }
}

TEST(RunnerThreads, ErrorsKeepTheirPlaceWithManyThreads) {
  Suite suite = TestSuite();
  CaseSpec broken = suite.cases.front();
  broken.id = "directional/broken";
  broken.shader = "no_such_shader";
  suite.cases.insert(suite.cases.begin() + 1, broken);
  const RunResult run = RunWithThreads(suite, 2);
  ASSERT_EQ(run.cases.size(), suite.cases.size());
  EXPECT_EQ(run.cases[1].id, "directional/broken");
  EXPECT_EQ(run.cases[1].status, CaseStatus::kError);
  EXPECT_NE(run.cases[0].status, CaseStatus::kError);
  EXPECT_NE(run.cases[2].status, CaseStatus::kError);
}

TEST(RunnerThreads, CancelStopsBeforeTheNextCaseAndKeepsTheFinishedOnesInOrder) {
  const Suite suite = TestSuite();
  ASSERT_GT(suite.cases.size(), 3u);
  Runner runner(TheCompiler(), TheRenderer());
  runner.set_threads(3);
  std::vector<std::string> seen;
  runner.set_cancel([&seen] { return seen.size() >= 2; });
  const RunResult run =
      runner.Run(suite, [&seen](CaseResult& result) { seen.push_back(result.id); });
  ASSERT_EQ(run.cases.size(), 2u);
  EXPECT_EQ(seen, (std::vector<std::string>{suite.cases[0].id, suite.cases[1].id}));
  EXPECT_EQ(run.cases[1].id, suite.cases[1].id);
}

}  // namespace
}  // namespace shadecheck
