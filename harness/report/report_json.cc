#include "harness/report/report_json.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>

namespace shadecheck {
namespace {

nlohmann::ordered_json FiniteOrNull(double value) {
  if (std::isfinite(value)) {
    return value;
  }
  return nullptr;
}

nlohmann::ordered_json MetricsJson(const CompareResult& comparison) {
  nlohmann::ordered_json metrics;
  metrics["compared"] = comparison.compared;
  metrics["excluded"] = comparison.excluded;
  metrics["over_tolerance"] = comparison.over_tolerance;
  metrics["non_finite"] = comparison.non_finite;
  metrics["fraction_over"] = comparison.fraction_over;
  metrics["max_abs_error"] = FiniteOrNull(comparison.max_abs_error);
  if (comparison.max_x >= 0 && comparison.max_y >= 0) {
    metrics["max_pixel"] = {comparison.max_x, comparison.max_y};
  } else {
    metrics["max_pixel"] = nullptr;
  }
  if (comparison.max_channel >= 0 && comparison.max_channel < kChannels) {
    metrics["max_channel"] = ChannelName(comparison.max_channel);
  } else {
    metrics["max_channel"] = nullptr;
  }
  metrics["rmse"] = FiniteOrNull(comparison.rmse);
  metrics["tolerance"] = comparison.abs_tolerance;
  if (comparison.used_bands) {
    metrics["ambiguous"] = comparison.ambiguous;
    metrics["undefined"] = comparison.undefined;
    metrics["band_median"] = comparison.band_median;
    metrics["band_p99"] = comparison.band_p99;
    metrics["band_median_ulps"] = comparison.band_median_ulps;
    metrics["band_p99_ulps"] = comparison.band_p99_ulps;
    const WorstPixel& w = comparison.worst;
    if (w.x >= 0) {
      nlohmann::ordered_json worst;
      worst["pixel"] = {w.x, w.y};
      worst["channel"] = ChannelName(w.channel);
      worst["expected"] = w.expected;
      worst["band"] = {FiniteOrNull(w.lo), FiniteOrNull(w.hi)};
      worst["actual"] = FiniteOrNull(w.actual);
      worst["margin"] = FiniteOrNull(w.margin);
      metrics["worst"] = std::move(worst);
    }
  }
  return metrics;
}

std::string_view ChangeKindName(ChangeKind kind) {
  switch (kind) {
    case ChangeKind::kNewFailure:
      return "new_failure";
    case ChangeKind::kFix:
      return "fix";
    case ChangeKind::kChangedStatus:
      return "changed_status";
    case ChangeKind::kChangedError:
      return "changed_error";
  }
  return "?";
}

nlohmann::ordered_json RegressionJson(const Regression& regression) {
  nlohmann::ordered_json json;
  json["path"] = regression.baseline;
  const auto count = [&regression](ChangeKind kind) {
    return std::count_if(regression.changes.begin(), regression.changes.end(),
                         [kind](const Change& change) { return change.kind == kind; });
  };
  json["new_failures"] = count(ChangeKind::kNewFailure);
  json["fixes"] = count(ChangeKind::kFix);
  json["changed_statuses"] = count(ChangeKind::kChangedStatus);
  json["changed_errors"] = count(ChangeKind::kChangedError);
  nlohmann::ordered_json changes = nlohmann::ordered_json::array();
  for (const Change& change : regression.changes) {
    nlohmann::ordered_json entry;
    entry["id"] = change.id;
    entry["submission"] = change.submission;
    entry["kind"] = ChangeKindName(change.kind);
    const auto side = [](std::optional<CaseStatus> status, std::optional<double> error) {
      if (!status) return nlohmann::ordered_json(nullptr);
      nlohmann::ordered_json state;
      state["status"] = StatusName(*status);
      if (error) state["max_abs_error"] = FiniteOrNull(*error);
      return state;
    };
    entry["before"] = side(change.before, change.before_error);
    entry["after"] = side(change.after, change.after_error);
    changes.push_back(std::move(entry));
  }
  json["changes"] = std::move(changes);
  return json;
}

}  // namespace

nlohmann::ordered_json EnvironmentJson(const Environment& environment) {
  nlohmann::ordered_json json;
  json["backend"] = environment.backend;
  json["frontend"] = environment.frontend;
  json["renderer"] = environment.renderer;
  json["gl_version"] = environment.gl_version;
  json["glslang_version"] = environment.glslang_version;
  json["spirv_tools_version"] = environment.spirv_tools_version;
  return json;
}

nlohmann::ordered_json CaseJson(const ReportCase& reported) {
  const CaseResult& result = reported.result;
  nlohmann::ordered_json json;
  json["id"] = result.id;
  json["submission"] = result.submission;
  json["shader"] = result.shader;
  json["path"] = result.path;
  if (!result.description.empty()) json["description"] = result.description;
  if (!result.effects.empty()) json["effects"] = result.effects;
  json["status"] = StatusName(result.status);
  if (reported.points) json["points"] = *reported.points;
  const GradeOutcome& grade = result.grade;
  if (!grade.matched.empty()) json["matched"] = grade.matched;
  if (!grade.corrections.empty()) json["corrections"] = grade.corrections;
  if (!result.notes.empty()) json["notes"] = result.notes;
  if (grade.retried) json["retried"] = true;
  if (result.golden) json["golden"] = true;
  if (!grade.feedback.sentence.empty()) {
    json["feedback"] = {{"sentence", grade.feedback.sentence}};
    if (!grade.feedback.edits.empty()) json["feedback"]["edits"] = grade.feedback.edits;
  }
  const std::string message = ReportedMessage(result);
  if (!result.comparison.has_value() && result.status != CaseStatus::kPass &&
      result.status != CaseStatus::kFail && result.status != CaseStatus::kXfail) {
    json["message"] = message;
    return json;
  }
  if (!message.empty()) json["message"] = message;
  if (result.comparison.has_value()) {
    json["metrics"] = MetricsJson(*result.comparison);
    json["metrics"]["depth_ties"] = result.depth_ties;
  }
  if (reported.images.any()) {
    nlohmann::ordered_json images = nlohmann::ordered_json::object();
    if (!reported.images.expected.empty()) images["expected"] = reported.images.expected;
    if (!reported.images.actual.empty()) images["actual"] = reported.images.actual;
    if (!reported.images.heatmap.empty()) images["heatmap"] = reported.images.heatmap;
    json["images"] = std::move(images);
  }
  return json;
}

nlohmann::ordered_json ReportJson(const Report& report) {
  nlohmann::ordered_json json;
  json["schema_version"] = kReportSchemaVersion;

  json["environment"] = EnvironmentJson(report.environment);

  if (report.shard) {
    nlohmann::ordered_json shard;
    shard["index"] = report.shard->index;
    shard["total"] = report.shard->total;
    shard["run_cases"] = report.shard->run_cases;
    json["shard"] = std::move(shard);
  }

  const StatusCounts counts = CountStatuses(report);
  nlohmann::ordered_json summary;
  for (const StatusRow& row : kStatuses) {
    // grade's statuses, only in reports that have them (a run's report keeps its keys).
    if (row.given_by != StatusGivenBy::kGrade || counts.*row.count > 0) {
      summary[row.count_name] = counts.*row.count;
    }
  }
  summary["total"] = report.cases.size();
  json["summary"] = std::move(summary);

  if (report.regression) json["baseline"] = RegressionJson(*report.regression);
  if (!report.profile.is_null()) json["profile"] = report.profile;

  nlohmann::ordered_json cases = nlohmann::ordered_json::array();
  for (const ReportCase& reported : report.cases) cases.push_back(CaseJson(reported));
  json["cases"] = std::move(cases);
  return json;
}

StatusCounts CountStatuses(const Report& report) {
  StatusCounts counts;
  for (const ReportCase& reported : report.cases) counts.Add(reported.result.status);
  return counts;
}

}  // namespace shadecheck
