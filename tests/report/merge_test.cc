#include "harness/report/merge.h"

#include <gtest/gtest.h>

#include "harness/report/report_writer.h"
#include "tests/support/sample_report.h"

namespace shadecheck {
namespace {

using testing::SampleCase;
using testing::SampleReport;

// Shard `index` of `total` of SampleReport()'s five cases.
Report ShardOf(int index, int total) {
  const Report whole = SampleReport();
  Report shard;
  shard.environment = whole.environment;
  shard.shard = ShardInfo{index, total, static_cast<int>(whole.cases.size())};
  for (std::size_t k = static_cast<std::size_t>(index); k < whole.cases.size();
       k += static_cast<std::size_t>(total)) {
    shard.cases.push_back(whole.cases[k]);
  }
  return shard;
}

TEST(MergeReportsTest, ShardsInterleaveBackIntoRunOrder) {
  const auto merged = MergeReports({ShardOf(2, 3), ShardOf(0, 3), ShardOf(1, 3)}, {"c", "a", "b"});
  ASSERT_TRUE(merged) << merged.error().message;
  EXPECT_EQ(ReportJson(*merged), ReportJson(SampleReport()));
}

TEST(MergeReportsTest, MissingShardIsError) {
  const auto merged = MergeReports({ShardOf(0, 3), ShardOf(2, 3)}, {"a", "c"});
  ASSERT_FALSE(merged);
  EXPECT_EQ(merged.error().message, "error: shard 1 of 3 is missing");
}

TEST(MergeReportsTest, ShardGivenTwiceIsError) {
  const auto merged = MergeReports({ShardOf(0, 2), ShardOf(0, 2)}, {"a", "b"});
  ASSERT_FALSE(merged);
  EXPECT_EQ(merged.error().message, "error: b and a are both shard 0 of 2");
}

TEST(MergeReportsTest, IncompleteShardIsError) {
  Report cut = ShardOf(1, 2);
  cut.cases.pop_back();
  const auto merged = MergeReports({ShardOf(0, 2), cut}, {"a", "b"});
  ASSERT_FALSE(merged);
  EXPECT_EQ(merged.error().message,
            "error: b holds 1 cases; shard 1 of 2 of 5 cases has 2 (an interrupted shard? resume "
            "it)");
}

TEST(MergeReportsTest, IdenticalDuplicatesAreKeptOnce) {
  const auto merged = MergeReports({SampleReport(), SampleReport()}, {"a", "b"});
  ASSERT_TRUE(merged);
  EXPECT_EQ(merged->cases.size(), 5u);
}

TEST(MergeReportsTest, ConflictingDuplicatesAreError) {
  Report other = SampleReport();
  other.cases = {SampleCase("ambient/basic", CaseStatus::kFail)};
  const auto merged = MergeReports({SampleReport(), other}, {"a/report.json", "b/report.json"});
  ASSERT_FALSE(merged);
  EXPECT_EQ(merged.error().message,
            "error: case 'ambient/basic' has different results in a/report.json and b/report.json");
}

TEST(MergeReportsTest, DifferentEnvironmentsAreError) {
  Report other = SampleReport();
  other.environment.gl_version = "4.5 (Core Profile) Mesa 23.0";
  const auto merged = MergeReports({SampleReport(), other}, {"a", "b"});
  ASSERT_FALSE(merged);
  EXPECT_EQ(merged.error().message.rfind("error: b was run on ", 0), 0u);
}

// Shards of one run share its --frontend: a glsl shard's verdicts are not the spirv run's.
TEST(MergeReportsTest, DifferentFrontEndsAreError) {
  Report other = SampleReport();
  other.environment.frontend = SampleReport().environment.frontend == "glsl" ? "spirv" : "glsl";
  const auto merged = MergeReports({SampleReport(), other}, {"a", "b"});
  ASSERT_FALSE(merged);
  EXPECT_NE(merged.error().message.find("do not merge (front end '" + other.environment.frontend +
                                        "' in b, '" + SampleReport().environment.frontend +
                                        "' in a)"),
            std::string::npos)
      << merged.error().message;
}

TEST(MergeReportsTest, ShardThatRanNothingTakesTheOthersEnvironment) {
  Report empty = ShardOf(0, 2);  // a grade shard of missing cases only: no worker said hello
  empty.environment = Environment{};
  const auto merged = MergeReports({empty, ShardOf(1, 2)}, {"a", "b"});
  ASSERT_TRUE(merged) << merged.error().message;
  EXPECT_EQ(ReportJson(*merged), ReportJson(SampleReport()));
}

TEST(MergeReportsTest, GradeAndRunReportsAreError) {
  Report graded = SampleReport();
  graded.graded = true;
  const auto merged = MergeReports({graded, SampleReport()}, {"a", "b"});
  ASSERT_FALSE(merged);
  EXPECT_EQ(merged.error().message,
            "error: b and a are not both grade reports (report.json with grades): grade and run "
            "reports do not merge");
}

TEST(MergeReportsTest, PointsTravelWithTheirCases) {
  Report whole = SampleReport();
  for (ReportCase& reported : whole.cases) reported.points = 2.5;
  Report first = whole, second = whole;
  first.shard = ShardInfo{0, 2, 5};
  second.shard = ShardInfo{1, 2, 5};
  first.cases = {whole.cases[0], whole.cases[2], whole.cases[4]};
  second.cases = {whole.cases[1], whole.cases[3]};
  const auto merged = MergeReports({second, first}, {"b", "a"});
  ASSERT_TRUE(merged) << merged.error().message;
  EXPECT_EQ(merged->cases[3].points, 2.5);
  EXPECT_EQ(ReportJson(*merged), ReportJson(whole));
}

}  // namespace
}  // namespace shadecheck
