// `shadecheck grade-worker`: the hidden subcommand grade's isolated workers run
// (harness/grade/worker_main.h).
#pragma once

#include "harness/grade/worker_main.h"

namespace CLI {
class App;
}  // namespace CLI

namespace shadecheck {

/// Adds the hidden `grade-worker` to `app`; parsing fills `args`.
void AddGradeWorkerCommand(CLI::App& app, GradeWorkerArgs& args);

/// The worker: runs the cases, talking to the grader over file descriptor 3. Exit code 0, or
/// 2 with a message on stderr.
int RunGradeWorkerCommand(const GradeWorkerArgs& args);

}  // namespace shadecheck
