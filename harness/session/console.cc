#include "harness/session/console.h"

#include <algorithm>
#include <cctype>
#include <cstdio>

#include "harness/grade/formulas.h"

namespace shadecheck {
namespace {

constexpr std::size_t kRunTagWidth = 5;    // "PASS ", "FAIL ", "XFAIL"; longer tags stay whole
constexpr std::size_t kGradeTagWidth = 7;  // "PASS   ", "TIMEOUT", "MISSING"

// The status in capitals, padded to `width`.
std::string Tag(CaseStatus status, std::size_t width) {
  std::string tag(StatusName(status));
  std::transform(tag.begin(), tag.end(), tag.begin(),
                 [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
  tag.resize(std::max(tag.size(), width), ' ');
  return tag;
}

}  // namespace

std::string CaseLine(const CaseResult& result, CaseLineStyle style) {
  const bool run = style == CaseLineStyle::kRun;
  std::string line = Tag(result.status, run ? kRunTagWidth : kGradeTagWidth) + " ";
  if (!run) line += result.submission + "  ";
  line += result.id;
  if (result.comparison) {
    const CompareResult& c = *result.comparison;
    char metrics[160];
    std::snprintf(metrics, sizeof metrics, "  max %.3g  over %lld", c.max_abs_error,
                  static_cast<long long>(c.over_tolerance));
    line += metrics;
    if (run && (c.ambiguous > 0 || c.undefined > 0)) {
      std::snprintf(metrics, sizeof metrics, "  ambiguous %lld  undefined %lld",
                    static_cast<long long>(c.ambiguous), static_cast<long long>(c.undefined));
      line += metrics;
    }
  }
  const bool show_message =
      run || result.status != CaseStatus::kPass || result.matched == kFixedFormula;
  if (!result.message.empty() && show_message) {
    line += (run ? "\n      " : "\n        ") + result.message;
  }
  return line;
}

std::string TotalsLine(const StatusCounts& counts) {
  std::string line;
  for (const StatusCountField& field : kStatusCountFields) {
    const std::int64_t count = counts.*field.count;
    const bool always = field.status == CaseStatus::kPass || field.status == CaseStatus::kFail;
    if (count == 0 && !always) continue;
    line += (line.empty() ? "" : ", ") + std::to_string(count) + " " + std::string(field.name);
  }
  return line;
}

int ExitCodeOf(const StatusCounts& counts) {
  const std::int64_t unexpected = counts.failed + counts.disagree + counts.errors +
                                  counts.timeouts + counts.crashes + counts.missing;
  return unexpected > 0 ? kExitFail : kExitPass;
}

std::string ResumingLine(std::size_t resumed, std::size_t total) {
  return "resuming: " + std::to_string(resumed) + " of " + std::to_string(total) +
         " cases from the journal";
}

std::string InterruptedLine(std::size_t done, std::size_t total) {
  return "interrupted after " + std::to_string(done) + " of " + std::to_string(total) +
         " cases; continue with the same command and --resume";
}

}  // namespace shadecheck
