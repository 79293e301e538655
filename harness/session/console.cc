#include "harness/session/console.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <utility>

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
  std::string line =
      std::to_string(counts.passed) + " passed, " + std::to_string(counts.failed) + " failed";
  const std::pair<std::int64_t, const char*> kOthers[] = {
      {counts.xfail, " xfail"},     {counts.disagree, " disagree"}, {counts.errors, " errors"},
      {counts.skipped, " skipped"}, {counts.timeouts, " timeouts"}, {counts.crashes, " crashes"},
      {counts.missing, " missing"},
  };
  for (const auto& [count, name] : kOthers) {
    if (count > 0) line += ", " + std::to_string(count) + name;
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

std::string KeptAfterWriteErrorLine() {
  return "the report folder keeps its previous report files, and the finished cases are in its "
         "journal: make room and continue with the same command and --resume";
}

}  // namespace shadecheck
