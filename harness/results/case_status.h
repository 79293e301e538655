// A case's status and the one table of statuses that every writer (report.json, the journal,
// report.html, the console, grades.json) iterates: its spelling, its count's name, whether it
// makes a session fail, and which commands give it.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>

namespace shadecheck {

/// Case status; ordered so that std::max of two keeps the worse.
enum class CaseStatus {
  kSkip,  // not run: listed under [[skip]] in cases/expectations.toml
  kPass,
  kXfail,     // failed, as its case file expects ([expect] status = "xfail")
  kFail,      // failed, or passed although expected to fail
  kDisagree,  // `--frontend both`: the two front ends' images get different pixel verdicts
  kError,
  kTimeout,  // grade: the case did not finish within its wall-clock or CPU-time limit
  kCrash,    // grade: the worker running the case died (a signal in Mesa or glslang)
  kMissing,  // grade: the submission has no file of the case's shader
};

/// How many statuses there are: CaseStatus's values are 0 to kStatusCount - 1.
inline constexpr std::size_t kStatusCount = static_cast<std::size_t>(CaseStatus::kMissing) + 1;

/// Cases per status, as report.json's `summary` gives them.
struct StatusCounts {
  std::int64_t passed = 0;
  std::int64_t failed = 0;
  std::int64_t xfail = 0;
  std::int64_t disagree = 0;
  std::int64_t errors = 0;
  std::int64_t skipped = 0;
  std::int64_t timeouts = 0;
  std::int64_t crashes = 0;
  std::int64_t missing = 0;

  /// Counts `n` more cases of `status`.
  constexpr void Add(CaseStatus status, std::int64_t n = 1);
};

/// Which commands give a status.
enum class StatusGivenBy {
  kEvery,  // run and grade
  kRun,    // run alone: grade draws through one front end, so no case of it disagrees
  kGrade,  // grade alone: its workers time out, crash, or find no file
};

/// One status as the writers spell and count it.
struct StatusRow {
  CaseStatus status;
  std::string_view spelling;          // in reports and journals: "pass"
  std::string_view count_name;        // report.json's `summary` key, TotalsLine's word: "passed"
  std::int64_t StatusCounts::*count;  // its count
  bool unexpected;                    // makes a session fail (exit 1, coloured bad)
  StatusGivenBy given_by;             // grade's statuses are in `summary` only when above 0;
                                      // run's alone are not in grades.json's counts
};

/// Every status once, in the order the summaries list them: report.json's `summary`,
/// TotalsLine and report.html's summary line. (grades.json's counts follow CaseStatus's order.)
inline constexpr std::array<StatusRow, kStatusCount> kStatuses = {{
    {CaseStatus::kPass, "pass", "passed", &StatusCounts::passed, false, StatusGivenBy::kEvery},
    {CaseStatus::kFail, "fail", "failed", &StatusCounts::failed, true, StatusGivenBy::kEvery},
    {CaseStatus::kXfail, "xfail", "xfail", &StatusCounts::xfail, false, StatusGivenBy::kEvery},
    {CaseStatus::kDisagree, "disagree", "disagree", &StatusCounts::disagree, true,
     StatusGivenBy::kRun},
    {CaseStatus::kError, "error", "errors", &StatusCounts::errors, true, StatusGivenBy::kEvery},
    {CaseStatus::kSkip, "skip", "skipped", &StatusCounts::skipped, false, StatusGivenBy::kEvery},
    {CaseStatus::kTimeout, "timeout", "timeouts", &StatusCounts::timeouts, true,
     StatusGivenBy::kGrade},
    {CaseStatus::kCrash, "crash", "crashes", &StatusCounts::crashes, true, StatusGivenBy::kGrade},
    {CaseStatus::kMissing, "missing", "missing", &StatusCounts::missing, true,
     StatusGivenBy::kGrade},
}};

/// `status`'s row of kStatuses.
constexpr const StatusRow& RowOf(CaseStatus status) {
  for (const StatusRow& row : kStatuses) {
    if (row.status == status) return row;
  }
  return kStatuses.front();  // unreachable: every status has a row (case_status_test.cc)
}

/// "skip", "pass", "xfail", "fail", "disagree", "error", "timeout", ...: the spelling in reports.
constexpr std::string_view StatusName(CaseStatus status) { return RowOf(status).spelling; }

/// Whether `status` makes a session fail (exit 1, coloured bad in report.html): fail, disagree,
/// error, timeout, crash, missing. Pass, xfail and skip are what the case files ask for.
constexpr bool Unexpected(CaseStatus status) { return RowOf(status).unexpected; }

constexpr void StatusCounts::Add(CaseStatus status, std::int64_t n) {
  this->*RowOf(status).count += n;
}

}  // namespace shadecheck
