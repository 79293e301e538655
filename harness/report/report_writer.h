// Writes a run's report folder: report.json (schema in docs/report.md) and, per failing case,
// expected, actual and heat-map PNGs.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "harness/core/result.h"
#include "harness/runner/case_result.h"

namespace shadecheck {

/// Version of the report.json layout; bumped on any incompatible change to docs/report.md.
inline constexpr int kReportSchemaVersion = 1;

/// The JSON document for `run` (no timestamps: identical runs give identical reports). Keys keep
/// the order docs/report.md lists them in; cases keep the run's order.
nlohmann::ordered_json ReportJson(const RunResult& run);

/// Writes an RGBA float image (row 0 at the bottom) as an 8-bit PNG, top row first, clamped to
/// [0, 1]: bytes are round(255 * v), no transfer function applied, NaN written as 0.
Result<void> WritePng(const std::filesystem::path& file, int width, int height,
                      const std::vector<float>& rgba);

/// The opaque heat-map colour (RGBA bytes) of one CompareResult::error_map value compared with
/// `tolerance`: black -> blue up to the tolerance, red -> yellow -> white above it, log-scaled
/// from tolerance / 16 to 1; NaN (excluded) is mid grey. docs/report.md shows the ramp.
std::array<std::uint8_t, 4> HeatmapColor(float error, double tolerance);

/// Writes report.json and the failing cases' images into `dir` (created if missing).
/// Images go first and report.json last, through a temporary file and a rename, so a report.json
/// that exists is complete. Files of earlier runs are not removed.
Result<void> WriteReport(const RunResult& run, const std::filesystem::path& dir);

/// File name stem for a case id's images: the id with every character outside [A-Za-z0-9._-]
/// replaced by '_' ("directional/a[x=1]" -> "directional_a_x_1_"); an empty id gives "_".
/// Within one report, a stem already taken by an earlier case gets "-2", "-3", ... appended.
std::string ImageStem(std::string_view case_id);

}  // namespace shadecheck
