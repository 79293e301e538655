#include "harness/report/baseline.h"

#include <limits>

#include <gtest/gtest.h>

#include "tests/support/sample_report.h"

namespace shadecheck {
namespace {

using testing::SampleCase;

constexpr double kInf = std::numeric_limits<double>::infinity();

Report Of(std::vector<ReportCase> cases) {
  Report report;
  report.cases = std::move(cases);
  return report;
}

TEST(ErrorChangedTest, DoublingCounts) {
  EXPECT_TRUE(ErrorChanged(0.01, 0.021));
  EXPECT_TRUE(ErrorChanged(0.021, 0.01));
  EXPECT_FALSE(ErrorChanged(0.01, 0.019));
}

TEST(ErrorChangedTest, NoiseBelowTheFloorDoesNot) {
  EXPECT_FALSE(ErrorChanged(1e-8, 5e-7));
  EXPECT_TRUE(ErrorChanged(1e-8, 2e-6));
}

TEST(ErrorChangedTest, InfinityAgainstFiniteCounts) {
  EXPECT_TRUE(ErrorChanged(0.5, kInf));
  EXPECT_FALSE(ErrorChanged(kInf, kInf));
}

TEST(CompareWithBaselineTest, NewFailureFixAndChangedError) {
  const Report before =
      Of({SampleCase("a/x", CaseStatus::kPass), SampleCase("a/y", CaseStatus::kFail),
          SampleCase("a/z", CaseStatus::kFail), SampleCase("a/w", CaseStatus::kPass)});
  Report after =
      Of({SampleCase("a/x", CaseStatus::kFail), SampleCase("a/y", CaseStatus::kPass),
          SampleCase("a/z", CaseStatus::kFail), SampleCase("a/w", CaseStatus::kPass),
          SampleCase("a/new", CaseStatus::kError), SampleCase("a/new2", CaseStatus::kPass)});
  after.cases[2].result.comparison->max_abs_error = 0.75;  // was 0.25
  const Regression r = CompareWithBaseline(before, after, "old/report.json");
  EXPECT_EQ(r.baseline, "old/report.json");
  ASSERT_EQ(r.changes.size(), 4u);
  EXPECT_EQ(r.changes[0].id, "a/x");
  EXPECT_EQ(r.changes[0].kind, ChangeKind::kNewFailure);
  EXPECT_EQ(r.changes[1].id, "a/y");
  EXPECT_EQ(r.changes[1].kind, ChangeKind::kFix);
  EXPECT_EQ(r.changes[2].id, "a/z");
  EXPECT_EQ(r.changes[2].kind, ChangeKind::kChangedError);
  EXPECT_EQ(r.changes[2].before_error, 0.25);
  EXPECT_EQ(r.changes[2].after_error, 0.75);
  EXPECT_EQ(r.changes[3].id, "a/new");
  EXPECT_EQ(r.changes[3].kind, ChangeKind::kNewFailure);
  EXPECT_FALSE(r.changes[3].before.has_value());
}

TEST(CompareWithBaselineTest, FailToErrorIsAStatusChange) {
  const Regression r = CompareWithBaseline(Of({SampleCase("a/x", CaseStatus::kFail)}),
                                           Of({SampleCase("a/x", CaseStatus::kError)}), "b");
  ASSERT_EQ(r.changes.size(), 1u);
  EXPECT_EQ(r.changes[0].kind, ChangeKind::kChangedStatus);
}

TEST(CompareWithBaselineTest, SubmissionsAreKeptApart) {
  Report before = Of({SampleCase("a/x", CaseStatus::kPass)});
  before.cases[0].result.submission = "zoe";
  const Regression r = CompareWithBaseline(before, Of({SampleCase("a/x", CaseStatus::kFail)}), "b");
  ASSERT_EQ(r.changes.size(), 1u);
  EXPECT_FALSE(r.changes[0].before.has_value());
}

}  // namespace
}  // namespace shadecheck
