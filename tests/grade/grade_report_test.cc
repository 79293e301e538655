#include "harness/grade/grade_report.h"

#include <gtest/gtest.h>

namespace shadecheck {
namespace {

// A report of one submission's three passing cases worth 0.1 point each: in binary floating
// point 0.1 + 0.1 + 0.1 is 0.30000000000000004.
Report TenthsReport() {
  Report report;
  for (const std::string id : {"a", "b", "c"}) {
    ReportCase reported;
    reported.result.id = id;
    reported.result.submission = "alice";
    reported.result.status = CaseStatus::kPass;
    reported.points = 0.1;
    report.cases.push_back(reported);
  }
  return report;
}

TEST(GradeReport, ScoresAreRoundedToTheScoreDecimals) {
  const auto scores = ScoresOf(TenthsReport());
  ASSERT_EQ(scores.size(), 1u);
  EXPECT_EQ(scores[0].second.earned, 0.3);
  EXPECT_EQ(scores[0].second.possible, 0.3);
}

TEST(GradeReport, GradesJsonCarriesTheRoundedScore) {
  const std::string json = GradesJson(ScoresOf(TenthsReport())).dump();
  EXPECT_NE(json.find("\"score\":0.3,\"possible\":0.3,"), std::string::npos) << json;
}

TEST(GradeReport, GradesJsonCountsEveryStatusAGradeGivesInStatusOrder) {
  const std::string json = GradesJson(ScoresOf(TenthsReport())).dump();
  EXPECT_NE(json.find("\"counts\":{\"skip\":0,\"pass\":3,\"xfail\":0,\"fail\":0,\"error\":0,"
                      "\"timeout\":0,\"crash\":0,\"missing\":0}"),
            std::string::npos)
      << json;
}

TEST(GradeReport, RoundScoreKeepsSixDecimals) {
  EXPECT_EQ(RoundScore(10.0 / 3.0), 3.333333);
  EXPECT_EQ(RoundScore(9.999999999999996), 10.0);
}

}  // namespace
}  // namespace shadecheck
