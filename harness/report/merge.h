// Combining reports into one: the shards of one run, or reports of disjoint cases
// (shadecheck merge; docs/scaling.md).
#pragma once

#include <string>
#include <vector>

#include "core/result.h"
#include "harness/report/report.h"

namespace shadecheck {

/// Merges `reports` (`names[i]` names reports[i] in errors). Shards of one run (every report has
/// a `shard`) must all be there, once each, and are interleaved back into the run's order; other
/// reports are concatenated in the order given. A case in two reports must be identical there
/// (kept once), else it is an error; so are differing environments.
Result<Report> MergeReports(const std::vector<Report>& reports,
                            const std::vector<std::string>& names);

}  // namespace shadecheck
