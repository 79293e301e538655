// `shadecheck grade`'s scheduler: each submission's cases run in a child worker process (the
// shadecheck binary re-executed as `grade-worker`), under a timeout per case (on its CPU time) and
// CPU-time and address-space limits; a case whose worker hangs or dies ends as kTimeout or
// kCrash and the submission's remaining cases go on in a fresh worker.
#pragma once

#include <chrono>
#include <csignal>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "harness/results/case_result.h"
#include "harness/runner/runner.h"

namespace shadecheck {

/// Seconds one case may run in its worker, by default (`grade --timeout`): on a CPU, or waiting
/// with no CPU time used; time stopped or kept from a CPU by the machine's load is not counted.
inline constexpr double kDefaultCaseTimeoutSeconds = 10.0;
/// The longest `grade --timeout`: an hour is far beyond any honest case (milliseconds), and
/// keeps every deadline within the range of the steady clock.
inline constexpr double kMaxCaseTimeoutSeconds = 3600.0;
/// `grade --time-budget`'s bounds on the timeout it derives: below half a second a slow machine's
/// correct case would time out; above the default a budget would only wait longer for loops.
inline constexpr double kMinBudgetTimeoutSeconds = 0.5;
/// What a case costs beyond its own run (the worker's start-up share, the comparison, the report),
/// taken off each case's part of a budget.
inline constexpr double kCaseOverheadSeconds = 0.3;

/// The per-case timeout that fits `pairs` cases on `jobs` workers into `budget_seconds` even if
/// every case ran to its timeout: budget × jobs / pairs less kCaseOverheadSeconds, kept within
/// [kMinBudgetTimeoutSeconds, kDefaultCaseTimeoutSeconds] (docs/platforms.md).
double BudgetTimeout(double budget_seconds, std::size_t pairs, int jobs);

/// A failing case's feedback may take this many times the case's timeout (or CPU-time limit)
/// beyond it: its first search of a shader draws every mutant of it (docs/grading.md#feedback).
/// If it does not finish, the case keeps its verdict without feedback.
inline constexpr double kFeedbackTimeouts = 3.0;

/// Address space a worker may map (RLIMIT_AS): llvmpipe and LLVM map ~0.5 GiB; room for a large
/// compile, while a runaway allocation fails long before the machine swaps.
inline constexpr std::uint64_t kDefaultWorkerAddressSpace = std::uint64_t{4} << 30;

/// How many processes this machine runs at once: the CPUs this process may run on
/// (sched_getaffinity), fewer under a cgroup CPU quota; at least 1. `grade -j` is capped at it.
int MachineCpus();

/// One submission's cases: every case of the suite, in its order.
struct SubmissionPlan {
  std::string submission;           // the folder as given on the command line
  std::vector<CaseResult> results;  // kMissing ones are final; the others are filled by Grade
  std::vector<std::size_t> to_run;  // indices into `results` a worker runs, in order
  std::string problem;  // why the folder cannot be graded ("alice: no such ..."); empty if it can
};

/// Plans `submission` over `suite`'s cases: the cases of a shader the folder has neither the
/// vertex nor the fragment file of are kMissing; a stage it lacks falls back to the lecture's.
/// A folder that does not exist (a dangling link included) makes every case kMissing; one that
/// cannot be graded (a symbolic-link loop, a regular file, an unreadable folder) makes every case
/// kError; either way `problem` and each case's message say why. Never throws.
SubmissionPlan PlanSubmission(const Suite& suite, const std::string& submission);

/// The folder `submission` names, so that two spellings of one folder compare equal (`alice`,
/// `alice/`, `./alice`, a symbolic link to it): its canonical path where it resolves, else its
/// absolute path lexically normalised, without a trailing separator. Never throws.
std::string SubmissionIdentity(const std::string& submission);

/// How the workers are started and limited.
struct GradeConfig {
  std::string worker_binary;  // the shadecheck executable
  SuiteChoice suite;          // the suite the workers load, as grade resolved it
  int jobs = 1;               // workers running at once
  double timeout_seconds = kDefaultCaseTimeoutSeconds;
  double cpu_seconds = 0.0;  // CPU time per case (RLIMIT_CPU); 0: timeout_seconds * threads
  std::uint64_t address_space = kDefaultWorkerAddressSpace;  // bytes, RLIMIT_AS
  int llvmpipe_threads = 1;                                  // LP_NUM_THREADS of each worker
  bool feedback = true;  // workers describe failures (harness/grade/feedback.h)
  std::string feedback_cache;  // the folder the workers share the feedback's images in; or none
  // The formulas each shader's cases may match (harness/grade/formulas.h), by shader name;
  // a shader not listed accepts the lecture's and the fixed ones.
  std::map<std::string, std::vector<std::string>, std::less<>> formulas;
  bool initializers_graded = false;  // a changed initialiser fails the case (rubric.toml)
};

/// Keeps the results of `plan` that `keep` accepts (by index), in order, and renumbers to_run:
/// a shard's or a resumed run's share of the submission.
void KeepResults(SubmissionPlan& plan, const std::function<bool(std::size_t index)>& keep);

/// Every submission graded.
struct GradeRun {
  Environment environment;                  // from the first worker that started; empty if none ran
  std::vector<SubmissionPlan> submissions;  // in the order given, every result final, no pixels
  bool interrupted = false;  // GradeCallbacks::stop said so: the results not reported are not final
  int workers_started = 0;   // workers that said hello
  // Their start-up summed: from the fork to the hello (exec, loading libraries, the GL context).
  std::chrono::nanoseconds worker_startup{0};
};

/// What Grade reports as it goes, both called from Grade's thread.
struct GradeCallbacks {
  /// A result became final (kMissing ones included). Its pixel data (a failing case's images) is
  /// there only during the call: Grade drops it afterwards, so a class's run holds no images.
  std::function<void(const SubmissionPlan&, const CaseResult&)> on_case;
  /// The first worker said hello: the versions it runs. Called once, before its first result.
  std::function<void(const Environment&)> on_environment;
  /// Asked whenever a worker's event or a signal wakes Grade; true ends the run at once: the
  /// workers are killed and their cases in flight, and those not started, are not reported.
  std::function<bool()> stop;
};

/// Signals that come from outside the worker, not from the program it runs: a worker that dies
/// of one the grader did not send is retried once (SIGSEGV, SIGABRT, SIGXCPU, ... are the
/// program's and are not).
inline constexpr int kOutsideSignals[] = {SIGKILL, SIGTERM, SIGINT, SIGHUP};

/// The command line of a worker for `submission` running `case_ids`, as Grade starts it.
std::vector<std::string> WorkerCommand(const GradeConfig& config, const std::string& submission,
                                       const std::vector<std::string>& case_ids);

/// Runs every plan's to_run cases in workers, config.jobs at a time, calling `callbacks.on_case`
/// as each result becomes final, kMissing ones included. A case whose worker has run its timeout
/// on a CPU (or, using no CPU time at all, waited that long) is kTimeout and its worker killed;
/// time a worker spends stopped (SIGSTOP) or waiting for a CPU is the machine's, not counted; a
/// worker that dies makes its case kCrash naming the signal (SIGXCPU: kTimeout). A timeout charges
/// that case alone: the submission's later cases run in a fresh worker, each under its own limits.
/// After a crash its later cases of the same shader are kCrash without running (the toolchain
/// crashes on the program, which they share); its other cases go on in a fresh worker. A worker
/// that ends before its hello has run nothing of the submission: every case it was given gets its
/// status. A worker killed by a signal the grader did not send (kOutsideSignals: the OOM killer's
/// SIGKILL, an operator's) is no fault of the submission: its case in flight and the rest run again
/// in a fresh worker, once; the case is marked `retried` and its message says so. Never fails:
/// whatever goes wrong with a worker is that submission's cases' status.
GradeRun Grade(std::vector<SubmissionPlan> plans, const GradeConfig& config,
               const GradeCallbacks& callbacks);

}  // namespace shadecheck
