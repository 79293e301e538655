#include "harness/cli/grade_console.h"

#include <map>
#include <set>

#include "harness/cases/toml_fields.h"   // FormatNumber
#include "harness/grade/grade_report.h"  // ScoresOf
#include "harness/grade/rubric.h"
#include "harness/session/console.h"

namespace shadecheck {
namespace {

constexpr int kScoreDigits = 6;  // significant digits of a score line, as in the gradebook

std::string ScoreLine(const std::string& submission, const Score& score) {
  StatusCounts counts;
  for (const auto& [status, count] : score.counts) counts.Add(status, count);
  return "score " + Printable(submission) + ": " + FormatNumber(score.earned, kScoreDigits) +
         " / " + FormatNumber(score.possible, kScoreDigits) + "  (" + TotalsLine(counts) + ")";
}

}  // namespace

std::string FailureLines(const Report& report) {
  std::string lines;
  for (const ReportCase& reported : report.cases) {
    if (Unexpected(reported.result.status)) {
      lines += CaseLine(reported.result, CaseLineStyle::kGrade) + "\n";
    }
  }
  return lines;
}

std::string ScoreLines(const Report& report) {
  // Each submission's notes once (a changed initialiser is noted by every case it affects).
  std::map<std::string, std::set<std::string>> notes;
  for (const ReportCase& reported : report.cases) {
    notes[reported.result.submission].insert(reported.result.notes.begin(),
                                             reported.result.notes.end());
  }
  std::string lines;
  for (const auto& [submission, score] : ScoresOf(report)) {
    lines += ScoreLine(submission, score) + "\n";
    for (const std::string& note : notes[submission]) {
      lines += "  note: " + Printable(note) + "\n";
    }
  }
  return lines;
}

}  // namespace shadecheck
