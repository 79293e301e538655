// Regression runs: a report compared case by case with an earlier one (run --baseline).
// The rule is documented in docs/regression.md.
#pragma once

#include <string>

#include "harness/report/report.h"

namespace shadecheck {

/// A max_abs_error change counts when the larger is over this many times the smaller: a doubling
/// or halving, well past the run-to-run noise of one Mesa build (none: rendering is deterministic).
inline constexpr double kErrorChangeRatio = 2.0;
/// Errors at or below this are rounding noise whatever their ratio: 2^-20, 8 float ULPs at 1.0.
inline constexpr double kErrorNoiseFloor = 1.0 / 1048576.0;

/// Whether a case's max_abs_error moved from `before` to `after` by the rule above (+inf for a
/// non-finite error or size mismatch counts as a change from or to any finite error).
bool ErrorChanged(double before, double after);

/// The changes of `current`'s cases against `baseline` (cases of the baseline not in `current`
/// are left out: a filtered or sharded run compares its own slice), in `current`'s order.
Regression CompareWithBaseline(const Report& baseline, const Report& current,
                               const std::string& baseline_path);

}  // namespace shadecheck
