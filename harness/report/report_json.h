// report.json's schema (docs/report.md), written: the JSON of a Report, of one case (also a
// journal line) and of the environment. harness/report/report_reader.h reads the same schema back.
#pragma once

#include <nlohmann/json.hpp>

#include "harness/report/report.h"
#include "harness/results/case_result.h"

namespace shadecheck {

/// Version of the report.json layout; bumped on any incompatible change to docs/report.md.
inline constexpr int kReportSchemaVersion = 3;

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
