#include "harness/report/merge.h"

#include <map>
#include <set>

#include "harness/report/report_writer.h"

namespace shadecheck {
namespace {

// The shards' cases in the run's order: case k of the run is case k / total of shard k % total.
// A case and the report it came from.
using Source = std::pair<const ReportCase*, std::size_t>;

Result<std::vector<Source>> Interleave(const std::vector<Report>& reports,
                                       const std::vector<std::string>& names) {
  const ShardInfo first = *reports[0].shard;
  std::map<int, std::size_t> by_index;
  for (std::size_t i = 0; i < reports.size(); ++i) {
    const ShardInfo& shard = *reports[i].shard;
    if (shard.total != first.total || shard.run_cases != first.run_cases) {
      return Fail("error: " + names[i] + " is shard " + std::to_string(shard.index) + " of " +
                  std::to_string(shard.total) + " with " + std::to_string(shard.run_cases) +
                  " cases, but " + names[0] + " is one of " + std::to_string(first.total) +
                  " with " + std::to_string(first.run_cases) + ": not shards of one run");
    }
    auto [it, inserted] = by_index.emplace(shard.index, i);
    if (!inserted) {
      return Fail("error: " + names[i] + " and " + names[it->second] + " are both shard " +
                  std::to_string(shard.index) + " of " + std::to_string(shard.total));
    }
    const int expected = first.run_cases > shard.index
                             ? (first.run_cases - shard.index + first.total - 1) / first.total
                             : 0;
    if (static_cast<int>(reports[i].cases.size()) != expected) {
      return Fail("error: " + names[i] + " holds " + std::to_string(reports[i].cases.size()) +
                  " cases; shard " + std::to_string(shard.index) + " of " +
                  std::to_string(shard.total) + " of " + std::to_string(first.run_cases) +
                  " cases has " + std::to_string(expected) + " (an interrupted shard? resume it)");
    }
  }
  for (int index = 0; index < first.total; ++index) {
    if (!by_index.contains(index)) {
      return Fail("error: shard " + std::to_string(index) + " of " + std::to_string(first.total) +
                  " is missing");
    }
  }
  std::vector<Source> cases;
  for (int k = 0; k < first.run_cases; ++k) {
    const std::size_t report = by_index[k % first.total];
    cases.emplace_back(&reports[report].cases[static_cast<std::size_t>(k / first.total)], report);
  }
  return cases;
}

}  // namespace

Result<Report> MergeReports(const std::vector<Report>& reports,
                            const std::vector<std::string>& names) {
  if (reports.empty()) return Fail("error: no reports to merge");
  Report merged;
  // A grade shard in which nothing ran (every case missing) knows no environment: any will do.
  std::size_t first = 0;
  while (first + 1 < reports.size() && reports[first].environment.backend.empty()) ++first;
  merged.environment = reports[first].environment;
  std::size_t sharded = 0;
  for (std::size_t i = 0; i < reports.size(); ++i) {
    if (!reports[i].environment.backend.empty() && reports[i].environment != merged.environment) {
      return Fail("error: " + names[i] + " was run on " + reports[i].environment.renderer + ", " +
                  reports[i].environment.gl_version + "; " + names[first] + " on " +
                  merged.environment.renderer + ", " + merged.environment.gl_version +
                  ": results of different environments do not merge (" +
                  *EnvironmentDifference(reports[i].environment, merged.environment,
                                         "in " + names[i], "in " + names[first]) +
                  ")");
    }
    sharded += reports[i].shard.has_value();
    if (reports[i].graded != reports[0].graded) {
      return Fail("error: " + names[i] + " and " + names[0] +
                  " are not both grade reports (report.json with grades): grade and run reports "
                  "do not merge");
    }
  }
  merged.graded = reports[0].graded;
  std::vector<Source> cases;
  if (sharded == reports.size()) {
    auto interleaved = Interleave(reports, names);
    if (!interleaved) return std::unexpected(interleaved.error());
    cases = std::move(*interleaved);
  } else if (sharded > 0) {
    return Fail(
        "error: some reports are shards and some are not; merge the shards of one run "
        "first");
  } else {
    for (std::size_t i = 0; i < reports.size(); ++i) {
      for (const ReportCase& reported : reports[i].cases) cases.emplace_back(&reported, i);
    }
  }
  std::map<CaseKey, std::pair<nlohmann::ordered_json, std::size_t>> seen;  // json, report
  for (const auto& [reported, report] : cases) {
    nlohmann::ordered_json json = CaseJson(*reported);
    auto [it, inserted] = seen.try_emplace(KeyOf(reported->result), json, report);
    if (inserted) {
      merged.cases.push_back(*reported);
    } else if (it->second.first != json) {
      return Fail("error: case '" + StemName(reported->result.submission, reported->result.id) +
                  "' has different results in " + names[it->second.second] + " and " +
                  names[report]);
    }
  }
  return merged;
}

}  // namespace shadecheck
