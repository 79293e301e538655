#include "harness/results/case_result.h"

namespace shadecheck {
namespace {

// Between the parts of a reported message.
constexpr std::string_view kSeparator = "; ";
// Before GradeOutcome::no_feedback.
constexpr std::string_view kNoFeedback = "no feedback: ";
// Around GradeOutcome::retry_signal.
constexpr std::string_view kRetriedBefore =
    "retried in a fresh worker: the first one was killed by ";
constexpr std::string_view kRetriedAfter = ", which the grader did not send";

void Append(std::string& message, std::string_view part) {
  if (!message.empty()) message += kSeparator;
  message += part;
}

// Where the last part of `message` starting with `start` begins, that part being the whole
// message or following a non-empty one and kSeparator; npos if none does.
std::size_t LastPart(std::string_view message, std::string_view start) {
  for (std::size_t at = message.rfind(start); at != std::string_view::npos;
       at = at == 0 ? std::string_view::npos : message.rfind(start, at - 1)) {
    if (at == 0) return 0;
    if (at > kSeparator.size() && message.substr(0, at).ends_with(kSeparator)) return at;
  }
  return std::string_view::npos;
}

// `message` without the part at `at` (LastPart) and the separator before it.
std::string_view Before(std::string_view message, std::size_t at) {
  return message.substr(0, at == 0 ? 0 : at - kSeparator.size());
}

}  // namespace

std::string ReportedMessage(const CaseResult& result) {
  const GradeOutcome& grade = result.grade;
  std::string message = result.message;
  if (!grade.feedback.sentence.empty()) Append(message, grade.feedback.sentence);
  if (!grade.no_feedback.empty()) Append(message, std::string(kNoFeedback) + grade.no_feedback);
  if (grade.retried && !grade.retry_signal.empty()) {
    Append(message, std::string(kRetriedBefore) + grade.retry_signal + std::string(kRetriedAfter));
  }
  return message;
}

void ReadReportedMessage(std::string_view reported, CaseResult& result) {
  GradeOutcome& grade = result.grade;
  grade.no_feedback.clear();
  grade.retry_signal.clear();
  std::string_view rest = reported;
  if (grade.retried && rest.ends_with(kRetriedAfter)) {
    const std::size_t at = LastPart(rest, kRetriedBefore);
    const std::size_t signal = at + kRetriedBefore.size();
    if (at != std::string_view::npos && signal + kRetriedAfter.size() < rest.size()) {
      grade.retry_signal = rest.substr(signal, rest.size() - kRetriedAfter.size() - signal);
      rest = Before(rest, at);
    }
  }
  // A case has feedback or why it has none (a graded case that failed, its search cut short).
  if (const std::string& sentence = grade.feedback.sentence; !sentence.empty()) {
    const std::size_t at = rest.size() - sentence.size();
    if (rest.ends_with(sentence) && (at == 0 || LastPart(rest, sentence) == at)) {
      rest = Before(rest, at);
    }
  } else if (const std::size_t at = LastPart(rest, kNoFeedback);
             !result.submission.empty() && result.status == CaseStatus::kFail &&
             at != std::string_view::npos && at + kNoFeedback.size() < rest.size()) {
    grade.no_feedback = rest.substr(at + kNoFeedback.size());
    rest = Before(rest, at);
  }
  result.message = rest;
}

}  // namespace shadecheck
