// report.json's schema (docs/report.md), written: the JSON of a Report, of one case (also a
// journal line) and of the environment. harness/report/report_reader.h reads the same schema back.
#pragma once

#include <array>
#include <cstdint>
#include <string_view>

#include <nlohmann/json.hpp>

#include "harness/report/report.h"
#include "harness/results/case_result.h"

namespace shadecheck {

/// Version of the report.json layout; bumped on any incompatible change to docs/report.md.
inline constexpr int kReportSchemaVersion = 2;

/// Cases per status, as report.json's `summary` gives them.
struct StatusCounts {
  std::int64_t passed = 0;
  std::int64_t failed = 0;
  std::int64_t xfail = 0;
  std::int64_t disagree = 0;  // --frontend both
  std::int64_t errors = 0;
  std::int64_t skipped = 0;
  std::int64_t timeouts = 0;  // grade only, as the two below
  std::int64_t crashes = 0;
  std::int64_t missing = 0;

  /// Counts `n` more cases of `status`.
  void Add(CaseStatus status, std::int64_t n = 1);
};

/// One status's count as the summaries name it.
struct StatusCountField {
  CaseStatus status;
  std::string_view name;  // report.json's `summary` key, also the word TotalsLine prints
  std::int64_t StatusCounts::*count;
  bool grade_only;  // in `summary` only when above 0: `timeout`, `crash`, `missing`
};

/// Every status's count in the one order the summaries list them: report.json's `summary`,
/// TotalsLine and report.html's summary line.
inline constexpr std::array<StatusCountField, 9> kStatusCountFields = {{
    {CaseStatus::kPass, "passed", &StatusCounts::passed, false},
    {CaseStatus::kFail, "failed", &StatusCounts::failed, false},
    {CaseStatus::kXfail, "xfail", &StatusCounts::xfail, false},
    {CaseStatus::kDisagree, "disagree", &StatusCounts::disagree, false},
    {CaseStatus::kError, "errors", &StatusCounts::errors, false},
    {CaseStatus::kSkip, "skipped", &StatusCounts::skipped, false},
    {CaseStatus::kTimeout, "timeouts", &StatusCounts::timeouts, true},
    {CaseStatus::kCrash, "crashes", &StatusCounts::crashes, true},
    {CaseStatus::kMissing, "missing", &StatusCounts::missing, true},
}};

/// Counts the cases of `report` by status.
StatusCounts CountStatuses(const Report& report);

/// The JSON document of `report` (no timestamps: identical runs give identical reports). Keys keep
/// the order docs/report.md lists them in; cases keep the run's order.
nlohmann::ordered_json ReportJson(const Report& report);

/// One case entry of report.json (also one line of the journal).
nlohmann::ordered_json CaseJson(const ReportCase& reported);

/// The versions of the parts under test as report.json and the journal record them.
nlohmann::ordered_json EnvironmentJson(const Environment& environment);

}  // namespace shadecheck
