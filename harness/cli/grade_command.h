// `shadecheck grade`: grades submission folders in isolated worker processes
// (harness/grade/grader.h), scores them by the rubric and writes the report folder.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "harness/cases/suite.h"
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

/// Grades; prints progress (a bar on a terminal, else one line per case), a score line per
/// submission and `N passed, N failed, ...`. Exit code: 0 when every case of every submission
/// is pass or xfail, 1 otherwise, 2 on bad input (case files, rubric, options) or an unwritable
/// report folder. With --platform, also writes that platform's results file for the one
/// submission (docs/platforms.md), always: when grading stops early, a file scoring 0 that gives
/// the error students would otherwise not see.
int RunGradeCommand(const GradeArgs& args);

}  // namespace shadecheck
