// What `run --profile` and `run --threads` add to `run`: the stage table, and the thread counts.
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

}  // namespace shadecheck
