// The worker side of `shadecheck grade`: a child process running one submission's cases on its
// own OSMesa context, reporting each over a pipe (harness/grade/worker_protocol.h).
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "core/result.h"
#include "harness/runner/runner.h"

namespace shadecheck {

/// How a worker runs its cases.
struct WorkerOptions {
  double cpu_seconds = 0.0;               // CPU time each case may use (RLIMIT_CPU), 0 for no limit
  bool feedback = true;  // describe failures by the edit of the own shader that explains them
  // Where the feedback keeps the images of its mutants for the other workers of the run (the
  // report folder's feedback-cache/); empty: in memory only.
  std::filesystem::path feedback_cache;
  bool interface_check = true;  // compare failing programs' uniforms with the suite's own shaders'
  // The formulas each shader's cases may match (harness/grade/formulas.h), by shader name; a
  // shader not listed accepts both.
  std::map<std::string, std::vector<std::string>, std::less<>> formulas;
  bool initializers_graded = false;  // a changed initialiser fails the case
  // Every case of the suite, whatever the worker runs (--filter, a shard, a resume): an edit the
  // feedback names must explain the submission's output on each case of its shader.
  std::vector<CaseSpec> all_cases;
};

/// Runs `suite`'s cases in order on one renderer and compiler (programs compiled once), writing a
/// hello and then one result per case to `out_fd`. Before each case it raises the process's
/// CPU-time limit to what it has used plus options.cpu_seconds, so a shader that loops forever
/// ends the process with SIGXCPU. A failing case whose program lacks a uniform the lecture's
/// program of the shader has (its binding's own folder, options.interface_check) and its sources do
/// not declare, or that it types differently, is an error naming it. Fails if the renderer cannot
/// start or the pipe breaks.
Result<void> ServeWorker(const Suite& suite, const WorkerOptions& options, int out_fd);

}  // namespace shadecheck
