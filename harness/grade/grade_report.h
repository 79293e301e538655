// The report folder of `shadecheck grade`: report.json with every submission's cases and their
// scores, the images of failing cases, and gradebook.csv (docs/grading.md).
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/result.h"
#include "harness/grade/rubric.h"
#include "harness/report/report.h"
#include "harness/report/report_writer.h"  // ReportFileOptions

namespace shadecheck {

/// The gradebook's file name in the report folder.
inline constexpr std::string_view kGradebookFile = "gradebook.csv";

/// report.json's `grades`: per submission its score, points possible and cases per status.
nlohmann::ordered_json GradesJson(const std::vector<std::pair<std::string, Score>>& scores);

/// Decimal places a score (earned and possible) is rounded to: shares of points are fractions
/// like 10/3 whose sums carry binary noise (9.999999999999996); a millionth of a point is below
/// any rubric's meaning and far above that noise (docs/grading.md).
inline constexpr int kScoreDecimals = 6;

/// `points` rounded to kScoreDecimals places.
double RoundScore(double points);

/// Each submission's score over `report`'s cases (their `points`, summed in case order, the sums
/// rounded by RoundScore), in the order the submissions first appear; the same for a whole run
/// and its merged shards.
std::vector<std::pair<std::string, Score>> ScoresOf(const Report& report);

/// Writes report.html, junit.xml, gradebook.csv and last report.json with `grades` (ScoresOf) of
/// `report` into `dir` (created if missing), each through a temporary name and a rename. The
/// images are expected to be there already (written as the cases finished).
Result<void> WriteGradeReportFiles(const Report& report, const std::filesystem::path& dir,
                                   const ReportFileOptions& options = {});

}  // namespace shadecheck
