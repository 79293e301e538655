// A report as every format is written from it: the cases' results without their pixel data (the
// images are already files in the report folder), so that a report read back from report.json, a
// journal or several shards writes the same files as the run that produced it.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "harness/results/case_result.h"

namespace shadecheck {

/// The files of a report folder (docs/report.md).
inline constexpr std::string_view kReportFile = "report.json";
inline constexpr std::string_view kJunitFile = "junit.xml";
inline constexpr std::string_view kHtmlReportFile = "report.html";
inline constexpr std::string_view kImagesFolder = "images";

/// Paths of a case's PNGs relative to the report folder, `/`-separated; empty when absent.
struct CaseImages {
  std::string expected;
  std::string actual;
  std::string heatmap;

  bool any() const { return !expected.empty() || !actual.empty() || !heatmap.empty(); }
  bool operator==(const CaseImages&) const = default;
};

/// One case of a report. `result` holds no images (width, height, expected, actual and the
/// comparison's error_map are empty); `images` says where they were written.
struct ReportCase {
  CaseResult result;
  CaseImages images;
  std::optional<double> points;  // grade: what the case is worth (cases/rubric.toml); nullopt:
                                 // a run's case, or one no rubric glob matches
};

/// Which slice of a sharded run a report holds (docs/scaling.md).
struct ShardInfo {
  int index = 0;
  int total = 1;
  int run_cases = 0;  // cases of the whole run, over all shards

  bool operator==(const ShardInfo&) const = default;
};

/// How a case moved against a baseline report (docs/regression.md).
enum class ChangeKind {
  kNewFailure,     // now fail or error; before pass, xfail, skip, or not in the baseline
  kFix,            // now pass or xfail; before fail or error
  kChangedStatus,  // any other status change (fail <-> error, pass <-> xfail, to or from skip)
  kChangedError,   // same status, max_abs_error moved by the rule of kErrorChangeRatio
};

/// One case that differs from the baseline.
struct Change {
  ChangeKind kind = ChangeKind::kChangedError;
  std::string submission;
  std::string id;
  std::optional<CaseStatus> before;  // nullopt: not in the baseline
  CaseStatus after = CaseStatus::kPass;
  std::optional<double> before_error;  // max_abs_error; +inf for null; nullopt without metrics
  std::optional<double> after_error;
};

/// A run compared with a baseline report.
struct Regression {
  std::string baseline;         // the baseline report's path as given
  std::vector<Change> changes;  // in run order
};

/// A whole report.
struct Report {
  Environment environment;
  std::optional<ShardInfo> shard;        // a sharded run's slice
  std::optional<Regression> regression;  // run --baseline
  std::vector<ReportCase> cases;         // in run order
  nlohmann::ordered_json profile;        // run --profile's stage times; null when not profiled
  bool graded = false;  // a grade report: report.json has `grades`, the folder a gradebook.csv
};

}  // namespace shadecheck
