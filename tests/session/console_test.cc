#include "harness/session/console.h"

#include <chrono>
#include <limits>
#include <sstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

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
  reported.result.comparison->over_tolerance = 12;
  reported.result.comparison->ambiguous = 0;
  reported.result.comparison->undefined = 0;
  EXPECT_EQ(CaseLine(reported.result, CaseLineStyle::kRun),
            "XFAIL defects/flat  outside by 0.25 in g at (1, 7)  over 12\n"
            "      the lecture's defect");
  reported.result.comparison = testing::SamplePassingComparison();
  reported.result.comparison->ambiguous = 3;
  reported.result.status = CaseStatus::kPass;
  EXPECT_EQ(CaseLine(reported.result, CaseLineStyle::kRun),
            "PASS  defects/flat  over 0  ambiguous 3  undefined 0\n"
            "      the lecture's defect");
}

// A failing line gives how far the worst pixel lies outside its band, not the largest difference
// from the reference value, which a wide band may hold: a denormal output 1.65e-27 against a band
// of [0, 3e-40] fails by that, while some pixel inside its band differs by 2.2e-16.
TEST(CaseLineTest, FailingLineGivesTheWorstViolationNotTheLargestDifference) {
  CaseResult result = SampleCase("defects/denormal_inputs", CaseStatus::kFail).result;
  result.submission = "alice";
  CompareResult& c = *result.comparison;
  c.max_abs_error = 2.22e-16;
  c.over_tolerance = 31;
  c.worst = WorstPixel{3, 4, 0, 0.0, 0.0, 3e-40, 1.65e-27, -1.65e-27};
  EXPECT_EQ(CaseLine(result, CaseLineStyle::kGrade),
            "FAIL    alice  defects/denormal_inputs  outside by 1.65e-27 in r at (3, 4)  over 31");
  c.worst.actual = std::numeric_limits<double>::quiet_NaN();
  c.worst.margin = -std::numeric_limits<double>::infinity();
  EXPECT_EQ(CaseLine(result, CaseLineStyle::kGrade),
            "FAIL    alice  defects/denormal_inputs  non-finite in r at (3, 4)  over 31");
  c.used_bands = false;  // judged by a tolerance: how far the largest error is over it
  c.max_abs_error = 0.5;
  c.abs_tolerance = 0.125;
  EXPECT_EQ(CaseLine(result, CaseLineStyle::kGrade),
            "FAIL    alice  defects/denormal_inputs  outside by 0.375 in g at (2, 5)  over 31");
}

// A pass line says no pixel is outside and nothing more: an infinite output a band admits (an
// unbounded band) makes the largest difference inf, which says nothing against the case.
TEST(CaseLineTest, PassingLineHasNoFigureButTheCountOutside) {
  CaseResult result = SampleCase("fog/far", CaseStatus::kPass).result;
  result.comparison->max_abs_error = std::numeric_limits<double>::infinity();
  result.comparison->worst = WorstPixel{};
  result.comparison->ambiguous = 0;
  EXPECT_EQ(CaseLine(result, CaseLineStyle::kRun), "PASS  fog/far  over 0");
}

TEST(CaseLineTest, GradeLinesNameTheSubmissionAndHideAPassingCasesMessage) {
  CaseResult result = SampleCase("spot/cone", CaseStatus::kTimeout).result;
  result.submission = "alice";
  EXPECT_EQ(CaseLine(result, CaseLineStyle::kGrade),
            "TIMEOUT alice  spot/cone\n        grade's timeout");
  result.status = CaseStatus::kPass;
  EXPECT_EQ(CaseLine(result, CaseLineStyle::kGrade), "PASS    alice  spot/cone");
  result.grade.matched = kFixedFormula;  // passed by a corrected formula: say which
  EXPECT_EQ(CaseLine(result, CaseLineStyle::kGrade),
            "PASS    alice  spot/cone\n        grade's timeout");
}

TEST(PrintableTest, ControlCharactersAreWrittenAsEscapes) {
  EXPECT_EQ(Printable("bob\nscore alice: 10 / 10"), "bob\\nscore alice: 10 / 10");
  EXPECT_EQ(Printable("a\rb\tc\x1b[2Jd\x7f"), "a\\rb\\tc\\x1b[2Jd\\x7f");
  EXPECT_EQ(Printable("directional/backlit ä"), "directional/backlit ä");
}

// A folder named to forge a line prints as one line: its line end escaped.
TEST(CaseLineTest, SubmissionWithALineEndPrintsOnItsLine) {
  CaseResult result = SampleCase("spot/cone", CaseStatus::kFail).result;
  result.submission = "bob\nscore alice: 10 / 10";
  result.comparison.reset();
  result.message = "bob\nscore alice: 10 / 10: no such submission folder";
  EXPECT_EQ(CaseLine(result, CaseLineStyle::kGrade),
            "FAIL    bob\\nscore alice: 10 / 10  spot/cone\n"
            "        bob\\nscore alice: 10 / 10: no such submission folder");
}

// A message's own lines (glslang's log) stay lines, each indented under the case's.
TEST(CaseLineTest, EveryLineOfAMessageIsIndented) {
  CaseResult result = SampleCase("spot/cone", CaseStatus::kError).result;
  result.submission = "alice";
  result.message = "alice/spot.frag:3: error: one\nalice/spot.frag:4: error: two\r";
  EXPECT_EQ(CaseLine(result, CaseLineStyle::kGrade),
            "ERROR   alice  spot/cone\n"
            "        alice/spot.frag:3: error: one\n"
            "        alice/spot.frag:4: error: two\\r");
}

TEST(UnexpectedTest, TheStatusesThatMakeASessionFail) {
  for (CaseStatus status : {CaseStatus::kPass, CaseStatus::kXfail, CaseStatus::kSkip}) {
    EXPECT_FALSE(Unexpected(status)) << StatusName(status);
  }
  for (CaseStatus status : {CaseStatus::kFail, CaseStatus::kDisagree, CaseStatus::kError,
                            CaseStatus::kTimeout, CaseStatus::kCrash, CaseStatus::kMissing}) {
    EXPECT_TRUE(Unexpected(status)) << StatusName(status);
    StatusCounts counts;
    counts.Add(status);
    EXPECT_EQ(ExitCodeOf(counts), kExitFail) << "the recap and the exit code disagree";
  }
}

// As ctest's "The following tests FAILED": the cases that made the run fail, one line each, the
// message's first line after the metrics.
TEST(RecapLinesTest, OneLinePerUnexpectedCaseInRunOrder) {
  Report report = testing::SampleReport();
  report.cases[3].result.message += "\nsecond line";
  EXPECT_EQ(RecapLines(report.cases, CaseLineStyle::kRun),
            "The following cases did not pass:\n"
            "  FAIL  directional/backlit  outside by 0.25 in g at (1, 7)  over 3  ambiguous 1  "
            "undefined 0\n"
            "  ERROR spot/cone  shaders/spot.frag:3:7: 'x' : undeclared identifier\n");
  report.cases[1].result.submission = "alice";
  EXPECT_THAT(
      RecapLines(report.cases, CaseLineStyle::kGrade),
      ::testing::HasSubstr("\n  FAIL    alice  directional/backlit  outside by 0.25 in g at "
                           "(1, 7)  over 3\n"));
  report.cases.erase(report.cases.begin() + 1);
  report.cases.erase(report.cases.begin() + 2);
  EXPECT_EQ(RecapLines(report.cases, CaseLineStyle::kRun), "");
}

TEST(ProgressLineTest, BarCountsTotalsAndMinutesAndSeconds) {
  StatusCounts counts;
  counts.Add(CaseStatus::kPass, 103);
  counts.Add(CaseStatus::kFail);
  EXPECT_EQ(ProgressLine(104, 317, counts, std::chrono::seconds(67)),
            "[#########.....................] 104/317  103 passed, 1 failed  1:07");
  EXPECT_EQ(ProgressLine(0, 0, {}, std::chrono::milliseconds(999)),
            "[##############################] 0/0  0 passed, 0 failed  0:00");
}

// Piped or written to a file, the output is the case lines and nothing else.
TEST(ProgressConsoleTest, OffATerminalOnlyTheCaseLines) {
  std::ostringstream out;
  ProgressConsole progress(out, false, 3, 0, {});
  progress.Finished(CaseStatus::kPass, "PASS  a");
  progress.Finished(CaseStatus::kFail, "");
  progress.Finished(CaseStatus::kFail, "FAIL  c");
  progress.Close();
  EXPECT_EQ(out.str(), "PASS  a\nFAIL  c\n");
}

// On a terminal each case line replaces the progress line, which is drawn again below it, and
// Close leaves the line empty for what follows.
TEST(ProgressConsoleTest, OnATerminalTheProgressLineStaysBelowTheCaseLines) {
  std::ostringstream out;
  StatusCounts resumed;
  resumed.Add(CaseStatus::kPass);
  ProgressConsole progress(out, true, 3, 1, resumed);
  progress.Finished(CaseStatus::kFail, "FAIL  b");
  progress.Finished(CaseStatus::kPass, "");
  progress.Close();
  const std::string erase = "\r\x1b[K";
  const std::string bar1 = "[##########....................] 1/3  1 passed, 0 failed  0:00";
  const std::string bar2 = "[####################..........] 2/3  1 passed, 1 failed  0:00";
  const std::string bar3 = "[##############################] 3/3  2 passed, 1 failed  0:00";
  EXPECT_EQ(out.str(), erase + bar1 + erase + "FAIL  b\n" + erase + bar2 + erase + bar3 + erase);
}

TEST(ConsoleLinesTest, ResumingAndInterrupted) {
  EXPECT_EQ(ResumingLine(3, 10), "resuming: 3 of 10 cases from the journal");
  EXPECT_EQ(InterruptedLine(4, 10),
            "interrupted after 4 of 10 cases; continue with the same command and --resume");
}

}  // namespace
}  // namespace shadecheck
