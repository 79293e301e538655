// Reading reports back: report.json files (baselines, shards to merge) and journal lines, into
// the Report that wrote them, so that writing it again gives the same files.
#pragma once

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "core/result.h"
#include "harness/report/report.h"

namespace shadecheck {

/// The status spelled `name` in reports ("pass", ...), if it is one.
std::optional<CaseStatus> StatusFromName(std::string_view name);

/// One case entry of report.json (CaseJson's output); `where` prefixes errors ("file:line").
Result<ReportCase> CaseFromJson(const nlohmann::json& json, const std::string& where);

/// The `environment` object of report.json or a journal's header.
Result<Environment> EnvironmentFromJson(const nlohmann::json& json, const std::string& where);

/// Reads `file` (a report.json, or a report folder holding one) written with any schema version
/// this build writes; the `baseline` section is not read back.
Result<Report> ReadReport(const std::filesystem::path& file);

}  // namespace shadecheck
