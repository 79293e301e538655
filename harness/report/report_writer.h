// Writes a run's report folder: report.json (schema in docs/report.md), junit.xml, report.html
// and, per failing case, expected, actual and heat-map PNGs.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/result.h"
#include "harness/report/report.h"
#include "harness/results/case_result.h"

namespace shadecheck {

/// Version of the report.json layout; bumped on any incompatible change to docs/report.md.
inline constexpr int kReportSchemaVersion = 2;

/// The files of a report folder (docs/report.md).
inline constexpr std::string_view kReportFile = "report.json";
inline constexpr std::string_view kJunitFile = "junit.xml";
inline constexpr std::string_view kHtmlReportFile = "report.html";
inline constexpr std::string_view kImagesFolder = "images";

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

/// Counts the cases of `report` by status.
StatusCounts CountStatuses(const Report& report);

/// The JSON document of `report` (no timestamps: identical runs give identical reports). Keys keep
/// the order docs/report.md lists them in; cases keep the run's order.
nlohmann::ordered_json ReportJson(const Report& report);

/// ReportJson of `run` with the image paths WriteReport would give its cases.
nlohmann::ordered_json ReportJson(const RunResult& run);

/// One case entry of report.json (also one line of the journal).
nlohmann::ordered_json CaseJson(const ReportCase& reported);

/// The versions of the parts under test as report.json and the journal record them.
nlohmann::ordered_json EnvironmentJson(const Environment& environment);

/// The name a case's image stem is made from: `id`, or `submission/id` for a submission's case.
std::string StemName(std::string_view submission, std::string_view id);

/// ImageStem of each name, in order, a stem already taken getting "-2", "-3", ...; computed over
/// a whole run before sharding so that every shard names a case's images alike.
std::vector<std::string> UniqueStems(const std::vector<std::string>& names);

/// The image paths `result` gets with `stem`: those of the images it holds data for.
CaseImages PlannedImages(const CaseResult& result, std::string_view stem);

/// `result` without its pixel data, with `images`.
ReportCase ToReportCase(CaseResult result, CaseImages images);

/// Writes the PNGs `result` holds data for into `dir`/images, named by `stem`; returns their paths.
Result<CaseImages> WriteCaseImages(const CaseResult& result, std::string_view stem,
                                   const std::filesystem::path& dir);

/// Writes `bytes` to `file` through `file`.tmp, fsync and rename: `file` is whole or absent.
Result<void> WriteFileAtomically(const std::filesystem::path& file, std::string_view bytes);

/// Writes report.html, junit.xml and last report.json of `report` into `dir` (created if missing),
/// each atomically. The images are expected to be there already.
Result<void> WriteReportFiles(const Report& report, const std::filesystem::path& dir);

/// Writes an RGBA float image (row 0 at the bottom) as an 8-bit PNG, top row first, clamped to
/// [0, 1]: bytes are round(255 * v), no transfer function applied, NaN written as 0.
Result<void> WritePng(const std::filesystem::path& file, int width, int height,
                      const std::vector<float>& rgba);

/// The opaque heat-map colour (RGBA bytes) of one CompareResult::error_map value compared with
/// `tolerance`: black -> blue up to the tolerance, red -> yellow -> white above it, log-scaled
/// from tolerance / 16 to 1; NaN (excluded) is mid grey. docs/report.md shows the ramp.
std::array<std::uint8_t, 4> HeatmapColor(float error, double tolerance);

/// Writes the failing cases' images, then WriteReportFiles, into `dir` (created if missing).
/// Images go first and report.json last, through a temporary file and a rename, so a report.json
/// that exists is complete. Files of earlier runs are not removed.
Result<void> WriteReport(const RunResult& run, const std::filesystem::path& dir);

/// File name stem for a case id's images: the id with every character outside [A-Za-z0-9._-]
/// replaced by '_' ("directional/a[x=1]" -> "directional_a_x_1_"); an empty id gives "_".
/// Within one report, a stem already taken by an earlier case gets "-2", "-3", ... appended.
std::string ImageStem(std::string_view case_id);

}  // namespace shadecheck
