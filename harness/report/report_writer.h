// Writes a run's report folder: report.json (schema in docs/report.md) and, per failing case,
// expected, actual and heat-map PNGs.
#pragma once

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "harness/core/result.h"
#include "harness/runner/case_result.h"

namespace shadecheck {

/// The JSON document for `run` (no timestamps: identical runs give identical reports).
nlohmann::json ReportJson(const RunResult& run);

/// Writes an RGBA float image (row 0 at the bottom) as an 8-bit PNG, top row first, clamped to [0, 1].
Result<void> WritePng(const std::filesystem::path& file, int width, int height,
                      const std::vector<float>& rgba);

/// Writes report.json and the failing cases' images into `dir` (created if missing).
Result<void> WriteReport(const RunResult& run, const std::filesystem::path& dir);

/// File name stem for a case id's images: the id with every character outside [A-Za-z0-9._-]
/// replaced by '_' ("directional/a[x=1]" -> "directional_a_x_1_").
std::string ImageStem(std::string_view case_id);

}  // namespace shadecheck
