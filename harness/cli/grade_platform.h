// `grade --platform`: the grade of the one submission, then that platform's results file
// (docs/platforms.md), written also when grading stops early.
#pragma once

#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "harness/cli/grade_options.h"
#include "harness/grade/rubric.h"
#include "harness/report/report.h"

namespace shadecheck {

/// What a graded run hands to the platform's results file.
struct Graded {
  std::optional<Report> report;              // set once the report files are written
  std::map<std::string, StudentView> views;  // by case id
  std::vector<RubricGroup> groups;
  std::filesystem::path report_dir;
};

/// Runs `grade` (its exit code) with stderr copied, then writes args.platform's results file to
/// args.platform_file: the graded report's, or, when grading stopped before a report, a file
/// scoring 0 that gives the error lines. More than one submission is an error in that file.
/// Returns `grade`'s exit code, or kExitBadInput when the file cannot be written.
int GradeForPlatform(const GradeArgs& args, const std::function<int(Graded&)>& grade);

}  // namespace shadecheck
