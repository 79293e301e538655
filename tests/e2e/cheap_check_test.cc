// The reference's cheap check against real renders: the whole lecture suite gives the same
// verdicts, pixel counts and error maps whether every pixel's band is computed or only those of
// the pixels the check cannot clear (Runner::set_exhaustive_bands).
#include <cmath>
#include <cstring>

#include <gtest/gtest.h>

#include "harness/runner/runner.h"
#include "tests/support/gl_session.h"
#include "tests/support/project_suite.h"

namespace shadecheck {
namespace {

Suite LectureSuite() { return testing::ProjectSuite(); }

RunResult RunSuite(const Suite& suite, bool exhaustive) {
  Runner runner(testing::TheCompiler(), testing::TheRenderer());
  runner.set_exhaustive_bands(exhaustive);
  runner.set_threads(2);
  return runner.Run(suite, nullptr);
}

// Equal floats, NaN equal to NaN (the error map's excluded pixels).
bool SameBits(const std::vector<float>& a, const std::vector<float>& b) {
  return a.size() == b.size() &&
         (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0);
}

TEST(CheapCheck, TheLectureSuiteGetsTheSameVerdictsAsWithEveryBand) {
  const Suite suite = LectureSuite();
  const RunResult every = RunSuite(suite, true);
  const RunResult cheap = RunSuite(suite, false);
  ASSERT_EQ(every.cases.size(), cheap.cases.size());
  ASSERT_GE(every.cases.size(), 300u);
  std::int64_t compared = 0, cleared = 0, failing_cases = 0, ambiguous = 0;
  for (std::size_t i = 0; i < every.cases.size(); ++i) {
    const CaseResult& a = every.cases[i];
    const CaseResult& b = cheap.cases[i];
    SCOPED_TRACE(a.id);
    ASSERT_EQ(a.id, b.id);
    EXPECT_EQ(a.status, b.status);
    EXPECT_EQ(a.message, b.message);
    ASSERT_EQ(a.comparison.has_value(), b.comparison.has_value());
    if (!a.comparison) continue;
    const CompareResult& x = *a.comparison;
    const CompareResult& y = *b.comparison;
    EXPECT_EQ(x.passed, y.passed);
    EXPECT_EQ(x.compared, y.compared);
    EXPECT_EQ(x.excluded, y.excluded);
    EXPECT_EQ(x.over_tolerance, y.over_tolerance);
    EXPECT_EQ(x.non_finite, y.non_finite);
    EXPECT_EQ(x.ambiguous, y.ambiguous);
    EXPECT_EQ(x.undefined, y.undefined);
    EXPECT_EQ(x.max_abs_error, y.max_abs_error);
    EXPECT_TRUE(SameBits(x.error_map, y.error_map)) << "the error maps differ";
    EXPECT_EQ(x.cleared, 0);
    compared += y.compared;
    cleared += y.cleared;
    failing_cases += x.passed ? 0 : 1;
    ambiguous += x.ambiguous;
  }
  // The comparison is only worth something if the suite has failing and ambiguous pixels and the
  // check clears most pixels.
  EXPECT_GT(failing_cases, 0);
  EXPECT_GT(ambiguous, 0);
  EXPECT_GT(cleared, compared / 2) << cleared << " of " << compared << " pixels cleared";
}

}  // namespace
}  // namespace shadecheck
