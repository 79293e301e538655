#include "harness/cli/grade_worker_command.h"

#include <iostream>
#include <utility>

#include <CLI/CLI.hpp>

#include "harness/cli/cli_common.h"
#include "harness/cli/suite_options.h"
#include "harness/grade/worker_protocol.h"

namespace shadecheck {

void AddGradeWorkerCommand(CLI::App& app, GradeWorkerArgs& args) {
  CLI::App* worker = app.add_subcommand("grade-worker", "");
  worker->group("");  // hidden: started by grade
  worker->add_option("--submission", args.submission)->required();
  worker->add_option("--suite", args.suite.suites)->allow_extra_args(false);
  worker->add_option("--cases", args.suite.cases);
  worker->add_option("--cpu-seconds", args.cpu_seconds);
  worker->add_flag("--no-feedback", args.no_feedback);
  worker->add_option("--feedback-cache", args.feedback_cache);
  worker->add_option("--initializers", args.initializers);
  worker->add_option("--accept", args.accept);
  worker->add_option("case_ids", args.case_ids);
}

int RunGradeWorkerCommand(const GradeWorkerArgs& args) {
  ReportFatalSignalsAfterFailedAllocations();
  // The submission's files, and the suite's own for the stages it does not include.
  auto loaded = LoadSuite(args.suite, {args.submission});
  if (!loaded) return PrintError(loaded.error());
  if (auto served = RunGradeWorker(std::move(*loaded), args, kWorkerMessageFd); !served) {
    return PrintError(served.error());
  }
  return kExitPass;
}

}  // namespace shadecheck
