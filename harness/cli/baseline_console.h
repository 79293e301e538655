// The console lines of a baseline comparison (run --baseline, merge --baseline;
// docs/regression.md): each change, then the counts.
#pragma once

#include <ostream>

#include "harness/report/report.h"

namespace shadecheck {

/// Prints `regression` to `out`: "against BASELINE:", one line per change, then the counts.
void PrintRegression(const Regression& regression, std::ostream& out);

}  // namespace shadecheck
