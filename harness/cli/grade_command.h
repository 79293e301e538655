// `shadecheck grade`: grades submission folders in isolated worker processes
// (harness/grade/grader.h), scores them by the rubric and writes the report folder.
#pragma once

#include "harness/cli/grade_options.h"

namespace shadecheck {

/// Grades; prints progress (a bar on a terminal, else one line per case), a score line per
/// submission and `N passed, N failed, ...`. Exit code: 0 when every case of every submission
/// is pass or xfail, 1 otherwise, 2 on bad input (case files, rubric, options) or an unwritable
/// report folder. With --platform, also writes that platform's results file for the one
/// submission (docs/platforms.md), always: when grading stops early, a file scoring 0 that gives
/// the error students would otherwise not see.
int RunGradeCommand(const GradeArgs& args);

}  // namespace shadecheck
