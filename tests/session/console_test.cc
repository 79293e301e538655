#include "harness/session/console.h"

#include <string>

#include <gtest/gtest.h>

#include "harness/grade/formulas.h"
#include "tests/support/sample_report.h"

namespace shadecheck {
namespace {

using testing::SampleCase;

TEST(TotalsLineTest, PassedAndFailedAlwaysTheOthersWhenThereAreAny) {
  StatusCounts counts;
  EXPECT_EQ(TotalsLine(counts), "0 passed, 0 failed");
  for (CaseStatus status : {CaseStatus::kMissing, CaseStatus::kSkip, CaseStatus::kXfail,
                            CaseStatus::kCrash, CaseStatus::kTimeout, CaseStatus::kError,
                            CaseStatus::kDisagree, CaseStatus::kPass, CaseStatus::kFail}) {
    counts.Add(status);
  }
  counts.Add(CaseStatus::kPass, 2);
  EXPECT_EQ(TotalsLine(counts),
            "3 passed, 1 failed, 1 xfail, 1 disagree, 1 errors, 1 skipped, 1 timeouts, "
            "1 crashes, 1 missing");
}

TEST(ExitCodeOfTest, OnlyPassXfailAndSkipExitZero) {
  for (CaseStatus status : {CaseStatus::kPass, CaseStatus::kXfail, CaseStatus::kSkip}) {
    StatusCounts counts;
    counts.Add(status);
    EXPECT_EQ(ExitCodeOf(counts), kExitPass) << StatusName(status);
  }
  for (CaseStatus status : {CaseStatus::kFail, CaseStatus::kDisagree, CaseStatus::kError,
                            CaseStatus::kTimeout, CaseStatus::kCrash, CaseStatus::kMissing}) {
    StatusCounts counts;
    counts.Add(CaseStatus::kPass, 100);
    counts.Add(status);
    EXPECT_EQ(ExitCodeOf(counts), kExitFail) << StatusName(status);
  }
}

TEST(CaseLineTest, RunLinesGiveTheIdMetricsAndEveryMessage) {
  ReportCase reported = SampleCase("defects/flat", CaseStatus::kXfail);
  reported.result.comparison->max_abs_error = 0.25;
  reported.result.comparison->over_tolerance = 12;
  reported.result.comparison->ambiguous = 0;
  reported.result.comparison->undefined = 0;
  EXPECT_EQ(CaseLine(reported.result, CaseLineStyle::kRun),
            "XFAIL defects/flat  max 0.25  over 12\n      the lecture's defect");
  reported.result.comparison->ambiguous = 3;
  reported.result.status = CaseStatus::kPass;
  EXPECT_EQ(CaseLine(reported.result, CaseLineStyle::kRun),
            "PASS  defects/flat  max 0.25  over 12  ambiguous 3  undefined 0\n"
            "      the lecture's defect");
}

TEST(CaseLineTest, GradeLinesNameTheSubmissionAndHideAPassingCasesMessage) {
  CaseResult result = SampleCase("spot/cone", CaseStatus::kTimeout).result;
  result.submission = "alice";
  EXPECT_EQ(CaseLine(result, CaseLineStyle::kGrade),
            "TIMEOUT alice  spot/cone\n        grade's timeout");
  result.status = CaseStatus::kPass;
  EXPECT_EQ(CaseLine(result, CaseLineStyle::kGrade), "PASS    alice  spot/cone");
  result.matched = kFixedFormula;  // passed by a corrected formula: say which
  EXPECT_EQ(CaseLine(result, CaseLineStyle::kGrade),
            "PASS    alice  spot/cone\n        grade's timeout");
}

TEST(ConsoleLinesTest, ResumingAndInterrupted) {
  EXPECT_EQ(ResumingLine(3, 10), "resuming: 3 of 10 cases from the journal");
  EXPECT_EQ(InterruptedLine(4, 10),
            "interrupted after 4 of 10 cases; continue with the same command and --resume");
}

}  // namespace
}  // namespace shadecheck
