// The results file a grading platform reads (Gradescope, PrairieLearn, GitHub Classroom) for one
// submission, made from the same report and scores as the gradebook (docs/platforms.md).
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/result.h"
#include "harness/grade/rubric.h"  // RubricGroup, StudentView
#include "harness/report/report.h"

namespace shadecheck {

/// A platform whose results file `grade --platform` writes.
enum class Platform { kGradescope, kPrairieLearn, kClassroom };

/// "gradescope", "prairielearn", "classroom": the spelling of `--platform`.
std::string_view PlatformName(Platform platform);

/// The platform spelt `name`, or nullopt.
std::optional<Platform> ParsePlatform(std::string_view name);

/// Every platform's name, in the order of Platform.
std::vector<std::string> PlatformNames();

/// Largest PrairieLearn results file: its external grader refuses larger ones (docs/platforms.md).
inline constexpr std::size_t kPrairieLearnMaxBytes = 1'000'000;

/// What a results file is made with besides the report.
struct PlatformOptions {
  // What students see of each case, by id (SuiteGrading::views); a case absent: StudentView{}.
  std::map<std::string, StudentView> views;
  double execution_seconds = 0.0;  // the grade's wall time (Gradescope's execution_time)
  // The report folder, where the failing cases' images are (PrairieLearn shows them inline,
  // AddImagesWithin).
  std::filesystem::path report_dir;
  // One test per group (the rubrics' `tests = "per_group"`, SuiteGrading::groups); empty: one
  // test per case.
  std::vector<RubricGroup> groups;
};

/// The results file of `platform` for the one submission of `report` (a grade report), as JSON
/// text: one test per case (or per group of `options.groups`), with its points, and the same
/// score as the gradebook.
std::string PlatformResultsJson(Platform platform, const Report& report,
                                const PlatformOptions& options);

/// The results file of `platform` when nothing could be graded: a score of 0 (PrairieLearn:
/// `gradable` false) and `why` as the message students see.
std::string PlatformFailureJson(Platform platform, std::string_view why);

/// Writes `json` to `file` through a temporary beside it (WriteFileAtomically), making its folder.
Result<void> WritePlatformFile(const std::filesystem::path& file, std::string_view json);

}  // namespace shadecheck
