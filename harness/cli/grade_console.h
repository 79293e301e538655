// What `grade` prints beyond a session's lines: the failures a progress bar left out, and each
// submission's score and notes.
#pragma once

#include <string>

#include "harness/report/report.h"

namespace shadecheck {

/// Each case of `report` whose status is Unexpected, as CaseLine gives it in grade's style (with
/// its feedback), one after another.
std::string FailureLines(const Report& report);

/// Per submission of `report`, in order: `score alice: 7.5 / 10  (3 passed, 1 failed)` (scores
/// by the points of its cases, ScoresOf), then each of its cases' notes once, `  note: ...`.
std::string ScoreLines(const Report& report);

}  // namespace shadecheck
