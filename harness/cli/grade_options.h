// The options of `shadecheck grade`, and the worker set-up they give (harness/grade/grader.h).
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "harness/cases/suite.h"
#include "harness/grade/grader.h"
#include "harness/grade/rubric.h"
#include "harness/session/session.h"

namespace CLI {
class App;
}  // namespace CLI

namespace shadecheck {

/// The options of `shadecheck grade`.
struct GradeArgs {
  std::vector<std::string> submissions;  // folders, as given
  SuiteChoice suite;                     // --suite, --cases (harness/cases/suite.h)
  CaseSelection selection;               // --filter, --exclude
  std::string report_dir;                // empty: ./shadecheck-report
  bool inline_images = false;            // report.html embeds its images
  int jobs = 1;                          // workers at once
  double timeout = 0.0;                  // seconds per case; 0: the default
  double time_budget = 0.0;              // --time-budget: seconds for the whole grade; 0: none
  bool no_feedback = false;              // skip the feedback on failures
  bool profile = false;                  // print where the workers' time went
  bool resume = false;                   // keep the journal's cases, grade the rest
  std::optional<std::string> shard;      // `--shard` as given (docs/scaling.md)
  std::string platform;                  // --platform: gradescope, prairielearn, classroom
  std::string platform_file;             // --platform-file: where its results file goes
};

/// Adds `grade` to `app`; parsing fills `args`.
void AddGradeCommand(CLI::App& app, GradeArgs& args);

/// Whether no submission folder is given twice (SubmissionIdentity), else an error naming the
/// second and how it was first given.
Result<void> CheckSubmissionsDistinct(const std::vector<std::string>& submissions);

/// How `args` start and limit the workers for `cases` cases of the suite `choice` graded by
/// `grading`, the feedback's cache in `report_dir`: -j capped at the machine's CPUs (said on
/// stderr), --time-budget's share per case (said on stdout).
GradeConfig GradeConfigOf(const GradeArgs& args, const SuiteChoice& choice,
                          const SuiteGrading& grading, std::size_t cases,
                          const std::filesystem::path& report_dir);

}  // namespace shadecheck
