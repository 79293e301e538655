// Before grading anyone, the grader checks the machine: one case rendered with the lecture's own
// shaders in a worker, exactly as submissions are run. If that does not pass, the fault is the
// machine's (no GL driver, a driver that crashes, another rasteriser) and nobody is charged.
#pragma once

#include <string>
#include <vector>

#include "harness/cases/case_file.h"
#include "core/result.h"
#include "harness/grade/grader.h"

namespace shadecheck {

/// The renderer the bands were derived for (docs/numerics.md): GL_RENDERER starts with it.
inline constexpr std::string_view kExpectedRenderer = "llvmpipe";

/// The case the preflight runs: the cheapest (fewest pixels times objects) of `selection` that
/// draws something, has a formula and that the lecture's shaders are expected to pass (not
/// xfail); if none is, the cheapest such case of `all`; if neither has one, a golden case so
/// chosen (a suite of golden cases alone). Null if there is none.
const CaseSpec* PreflightCase(const std::vector<CaseSpec>& selection,
                              const std::vector<CaseSpec>& all);

/// Runs `spec` with the shaders of `lecture` (the project's shaders/) in a worker started as
/// Grade starts them, under `config`. Returns the environment the worker reported when the case
/// passes; otherwise fails saying what happened ("error: the lecture's shaders do not pass ..."),
/// and the run must not charge anyone. `stop` as GradeCallbacks::stop; a stopped preflight fails
/// with `kPreflightStopped`.
Result<Environment> RunPreflight(const CaseSpec& spec, const std::string& lecture,
                                 const GradeConfig& config, const std::function<bool()>& stop);

/// RunPreflight's message when `stop` ended it.
inline constexpr std::string_view kPreflightStopped = "preflight stopped";

/// A warning when `environment` is not the renderer the bands were made for, else empty: the
/// preflight passing says the lecture's case renders within its bands, not that every case will.
std::string RendererWarning(const Environment& environment);

}  // namespace shadecheck
