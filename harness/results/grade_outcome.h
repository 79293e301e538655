// What grade adds to a case's result (CaseResult::grade); every command else leaves it empty.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace shadecheck {

/// The formula grade matched a case's output to (GradeOutcome::matched; docs/grading.md): the
/// binding's as written (the lecture's, or a suite's own).
inline constexpr std::string_view kAsWrittenFormula = "as_written";
/// What rubrics and reports before schema 3 call kAsWrittenFormula; read as it.
inline constexpr std::string_view kOldAsWrittenFormula = "lecture";
/// The formula as written with any combination of its shader's corrections ([corrections]).
inline constexpr std::string_view kFixedFormula = "fixed";

/// Grade's feedback on a failing case (docs/grading.md#feedback, harness/grade/feedback.h).
struct CaseFeedback {
  std::string sentence;  // what the feedback says; empty: no feedback
  // The edits of the suite's own shader it names, each "spot.frag:65:22: pow(spotCos,
  // SpotExponent) → pow(spotCos, SpotExponent + 1.0)" (more than one when no case of the shader
  // tells them apart); none when no edit explains every case.
  std::vector<std::string> edits;
};

/// What grade alone knows of a case: the formula its output matched, its feedback, whether it
/// ran twice. The submission is not here but in CaseResult: it is half of the key a case is known
/// by (CaseKey), which plans, journals, shards, merges and baselines use under run too, empty
/// there.
struct GradeOutcome {
  // The accepted formula the output lies in (kAsWrittenFormula, kFixedFormula), with the
  // corrections the fixed one makes ("renormalize_normal"); empty when none matched.
  std::string matched;
  std::vector<std::string> corrections;
  CaseFeedback feedback;
  // Why a failing case has no feedback, when its search was cut short ("it did not finish within
  // ..."); empty otherwise.
  std::string no_feedback;
  bool retried = false;      // run again in a fresh worker after a signal the grader did not send
  std::string retry_signal;  // that signal's name ("SIGKILL"), if known
};

}  // namespace shadecheck
