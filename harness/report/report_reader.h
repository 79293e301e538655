// Reading reports back: report.json files (baselines, shards to merge) and journal lines, into
// the Report that wrote them, so that writing it again gives the same files.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "core/result.h"
#include "harness/io/file_reader.h"
#include "harness/report/report.h"

namespace shadecheck {

/// Largest report.json or journal read, in bytes: above what a class's grade writes
/// (docs/using.md's limits), and low enough that nlohmann's tree of a file, several times its size,
/// fits in memory.
inline constexpr std::uint64_t kMaxReportFileBytes = std::uint64_t{256} << 20;

/// How ReadFile names and bounds a report.json (harness/io/file_reader.h).
inline constexpr FileKind kReportFileKind{"the report", kMaxReportFileBytes};

/// `text` as JSON; `where` is where the text starts (a journal's line). An error reads
/// `path:line:col: what is wrong`, a number beyond a double's range among them.
Result<nlohmann::json> ParseJson(std::string_view text, const SourcePos& where);

/// Fails `where: images.KIND: why` unless each image path of `reported` lies inside `folder`
/// (ResolveInside): a report or journal names its images relative to its own folder.
Result<void> CheckImagePaths(const ReportCase& reported, const std::filesystem::path& folder,
                             const std::string& where);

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
