#include "harness/results/case_result.h"

#include <string>

#include <gtest/gtest.h>

namespace shadecheck {
namespace {

CaseResult Graded(CaseStatus status, std::string message) {
  CaseResult result;
  result.submission = "alice";
  result.status = status;
  result.message = std::move(message);
  return result;
}

// `result`'s message read back from what a report writes of it.
CaseResult ReadBack(const CaseResult& result) {
  CaseResult read = result;  // the fields a report keeps apart
  read.message = "not read";
  read.grade.no_feedback = "not read";
  read.grade.retry_signal = "not read";
  ReadReportedMessage(ReportedMessage(result), read);
  return read;
}

TEST(ReportedMessage, IsTheMessageAloneWithoutGradesParts) {
  EXPECT_EQ(ReportedMessage(Graded(CaseStatus::kError, "a.frag:1:2: what")), "a.frag:1:2: what");
}

TEST(ReportedMessage, AppendsTheFeedbackThenTheRetry) {
  CaseResult result = Graded(CaseStatus::kFail, "3 pixels outside");
  result.grade.feedback.sentence = "explained: a → b";
  result.grade.retried = true;
  result.grade.retry_signal = "SIGKILL";
  EXPECT_EQ(ReportedMessage(result),
            "3 pixels outside; explained: a → b; retried in a fresh worker: the first one was "
            "killed by SIGKILL, which the grader did not send");
}

TEST(ReportedMessage, SaysWhyThereIsNoFeedback) {
  CaseResult result = Graded(CaseStatus::kFail, "");
  result.grade.no_feedback = "the worker ended while searching";
  EXPECT_EQ(ReportedMessage(result), "no feedback: the worker ended while searching");
}

TEST(ReadReportedMessage, TakesGradesPartsApart) {
  CaseResult result = Graded(CaseStatus::kFail, "3 pixels outside");
  result.grade.feedback.sentence = "explained: a → b";
  result.grade.retried = true;
  result.grade.retry_signal = "SIGKILL";
  const CaseResult read = ReadBack(result);
  EXPECT_EQ(read.message, "3 pixels outside");
  EXPECT_EQ(read.grade.retry_signal, "SIGKILL");
  EXPECT_EQ(read.grade.no_feedback, "");
}

TEST(ReadReportedMessage, TakesTheMissingFeedbackApart) {
  CaseResult result = Graded(CaseStatus::kFail, "expected to fail (x) but passed");
  result.grade.no_feedback = "it did not finish within 1 s of CPU time";
  const CaseResult read = ReadBack(result);
  EXPECT_EQ(read.message, "expected to fail (x) but passed");
  EXPECT_EQ(read.grade.no_feedback, "it did not finish within 1 s of CPU time");
}

// A feedback sentence that itself says there is none is the feedback, not its absence.
TEST(ReadReportedMessage, FeedbackSayingNoFeedbackStaysTheFeedback) {
  CaseResult result = Graded(CaseStatus::kFail, "");
  result.grade.feedback.sentence = "no feedback: the mutants did not compile";
  const CaseResult read = ReadBack(result);
  EXPECT_EQ(read.message, "");
  EXPECT_EQ(read.grade.no_feedback, "");
  EXPECT_EQ(ReportedMessage(read), "no feedback: the mutants did not compile");
}

// Under run a message is never taken apart, whatever it says.
TEST(ReadReportedMessage, LeavesARunsMessageWhole) {
  CaseResult result = Graded(CaseStatus::kFail, "x; no feedback: y");
  result.submission.clear();
  const CaseResult read = ReadBack(result);
  EXPECT_EQ(read.message, "x; no feedback: y");
  EXPECT_EQ(read.grade.no_feedback, "");
}

// Whatever the message, reading it apart and writing it again gives it back.
TEST(ReadReportedMessage, WritesBackWhatItRead) {
  for (const std::string reported :
       {"", "; ", "no feedback: ", "a; no feedback: b; no feedback: c", "; no feedback: x",
        "retried in a fresh worker: the first one was killed by , which the grader did not send",
        "x; retried in a fresh worker: the first one was killed by S, which the grader did not "
        "send"}) {
    for (const bool retried : {false, true}) {
      for (const std::string sentence : {"", "x", "c", "no feedback: x"}) {
        CaseResult read = Graded(CaseStatus::kFail, "");
        read.grade.retried = retried;
        read.grade.feedback.sentence = sentence;
        // As report.md says, a sentence ends the message (but for a retry), alone or after a
        // part of its own.
        const bool after_a_part =
            reported.size() > sentence.size() + 2 && reported.ends_with("; " + sentence);
        if (!sentence.empty() && reported != sentence && !after_a_part) continue;
        ReadReportedMessage(reported, read);
        EXPECT_EQ(ReportedMessage(read), reported) << retried << " " << sentence;
      }
    }
  }
}

}  // namespace
}  // namespace shadecheck
