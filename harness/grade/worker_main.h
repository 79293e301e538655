// What a grade worker process does from its arguments (`shadecheck grade-worker`, the command
// line WorkerCommand in harness/grade/grader.h writes) to ServeWorker: the cases by id, the
// formulas accepted, and the last words of a fault after a failed allocation.
#pragma once

#include <string>
#include <vector>

#include "core/result.h"
#include "harness/cases/suite.h"

namespace shadecheck {

/// The arguments of a grade worker.
struct GradeWorkerArgs {
  std::string submission;
  SuiteChoice suite;  // as grade resolved it: SHADECHECK_SUITE is not read again
  double cpu_seconds = 0.0;
  bool no_feedback = false;
  std::string feedback_cache;         // the feedback's cache folder, or empty
  std::string initializers;           // "graded", or empty: ignored
  std::vector<std::string> accept;    // SHADER=FORMULA,FORMULA (harness/grade/formulas.h)
  std::vector<std::string> case_ids;  // in the order to run
};

/// From now on, a fault right after an allocation failed (errno is ENOMEM) under the process's
/// address-space limit writes a line naming that limit to stderr before the process dies of it:
/// almost always the limit is the cause, and the grader then names it in the crash message.
void ReportFatalSignalsAfterFailedAllocations();

/// Runs `args.case_ids` of `suite` (loaded with the submission as its source folder; the suite's
/// own files serve the stages it does not include) by ServeWorker, writing to `out_fd`. An
/// unknown case id, an --accept that is not SHADER=FORMULA,... and ServeWorker's failures are
/// errors reading `error: ...`.
Result<void> RunGradeWorker(Suite suite, const GradeWorkerArgs& args, int out_fd);

}  // namespace shadecheck
