// `shadecheck run`: the case suite through the pipeline, into the report folder, with expected
// failures and skips, sharding, a crash-safe journal, --resume and --baseline.
#pragma once

#include "harness/cli/run_options.h"

namespace shadecheck {

/// Runs the suite and writes the reports. Exit code 0 when nothing is unexpected, 1 when a case
/// fails or errs unexpectedly, 2 on bad input, kExitInterrupted when interrupted.
int RunRunCommand(const RunArgs& args);

}  // namespace shadecheck
