// The worker side of `shadecheck grade`: a child process running one submission's cases on its
// own OSMesa context, reporting each over a pipe (harness/grade/worker_protocol.h).
#pragma once

#include "harness/core/result.h"
#include "harness/runner/runner.h"

namespace shadecheck {

/// How a worker runs its cases.
struct WorkerOptions {
  double cpu_seconds = 0.0;  // CPU time each case may use (RLIMIT_CPU), 0 for no limit
  bool feedback = true;      // describe failures with the closest lighting variant
};

/// Runs `suite`'s cases in order on one renderer and compiler (programs compiled once), writing a
/// hello and then one result per case to `out_fd`. Before each case it raises the process's
/// CPU-time limit to what it has used plus options.cpu_seconds, so a shader that loops forever
/// ends the process with SIGXCPU. Fails if the renderer cannot start or the pipe breaks.
Result<void> ServeWorker(const Suite& suite, const WorkerOptions& options, int out_fd);

}  // namespace shadecheck
