// The report folder of `shadecheck grade`: report.json with every submission's cases and their
// scores, the images of failing cases, and gradebook.csv (docs/grading.md).
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "harness/core/result.h"
#include "harness/grade/rubric.h"
#include "harness/runner/case_result.h"

namespace shadecheck {

/// The gradebook's file name in the report folder.
inline constexpr std::string_view kGradebookFile = "gradebook.csv";

/// report.json's `grades`: per submission its score, points possible and cases per status.
nlohmann::ordered_json GradesJson(const std::vector<std::pair<std::string, Score>>& scores);

/// Writes `run` (cases of every submission, each with its `submission`) as WriteReport does, then
/// report.json again with `grades` added, and gradebook.csv; each file through a temporary name
/// and a rename.
Result<void> WriteGradeReport(const RunResult& run,
                              const std::vector<std::pair<std::string, Score>>& scores,
                              const std::filesystem::path& dir);

}  // namespace shadecheck
