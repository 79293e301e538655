// What `--profile` adds to a `run` or `grade` session (the stage tables) and how `run --threads`
// shares the cores with llvmpipe.
#pragma once

#include <chrono>
#include <string>

#include "harness/results/case_result.h"

namespace shadecheck {

/// Reference threads `run` uses by default: one per core.
int DefaultRunThreads();

/// Sets LP_NUM_THREADS (llvmpipe's rasteriser threads) for a run with `reference_threads`
/// reference threads, unless the environment already sets it; call before creating the context.
/// Returns the value in effect.
std::string ChooseLlvmpipeThreads(int reference_threads);

/// The `--profile` table: per stage its total, share of the stage sum and mean per case, then the
/// report files' writing time `report_write`, the wall time, the harness overhead (all but
/// llvmpipe's draw and the reference), and this process's CPU time and peak resident memory.
std::string ProfileTable(const RunResult& run, std::chrono::nanoseconds report_write,
                         const std::string& llvmpipe_threads);

/// What `grade --profile` sums over the cases a grade run judged in its workers.
struct GradeProfile {
  StageTimes totals;          // every judged case's stages
  std::int64_t cases = 0;     // judged in a worker (not missing, timed out or crashed)
  StageTimes given_feedback;  // the stages of the failing cases that got feedback
  std::int64_t feedback_cases = 0;
  std::chrono::nanoseconds wall{0};  // Grade, from the first worker's start to the last result
  int workers = 0;                   // GradeRun::workers_started
  std::chrono::nanoseconds worker_startup{0};

  /// Counts `result` in.
  void Add(const CaseResult& result);
};

/// The `grade --profile` table: the stages as ProfileTable gives them, feedback included, over
/// every case the workers judged; the feedback's time per failing case against that case's own;
/// the workers' start-up; the wall time with `jobs` workers; the workers' CPU time and the
/// largest one's peak resident memory.
std::string GradeProfileTable(const GradeProfile& profile, int jobs);

}  // namespace shadecheck
