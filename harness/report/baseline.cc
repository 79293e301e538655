#include "harness/report/baseline.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace shadecheck {
namespace {

// What a baseline compares as a failure (docs/regression.md): narrower than Unexpected().
bool FailedOrErred(CaseStatus status) {
  return status == CaseStatus::kFail || status == CaseStatus::kError;
}

std::optional<double> MaxError(const CaseResult& result) {
  if (!result.comparison) return std::nullopt;
  return result.comparison->max_abs_error;
}

}  // namespace

bool ErrorChanged(double before, double after) {
  if (std::isnan(before) || std::isnan(after)) return false;
  if (std::isinf(before) != std::isinf(after)) return true;
  if (std::isinf(before)) return false;  // both +inf
  const double larger = std::max(before, after);
  const double smaller = std::min(before, after);
  if (larger <= kErrorNoiseFloor) return false;
  return larger > kErrorChangeRatio * smaller;
}

Regression CompareWithBaseline(const Report& baseline, const Report& current,
                               const std::string& baseline_path) {
  std::map<CaseKey, const CaseResult*> before_by_key;
  for (const ReportCase& reported : baseline.cases) {
    before_by_key.emplace(KeyOf(reported.result), &reported.result);
  }
  Regression regression;
  regression.baseline = baseline_path;
  for (const ReportCase& reported : current.cases) {
    const CaseResult& now = reported.result;
    const auto it = before_by_key.find(KeyOf(now));
    const CaseResult* before = it == before_by_key.end() ? nullptr : it->second;
    Change change;
    change.submission = now.submission;
    change.id = now.id;
    change.after = now.status;
    change.after_error = MaxError(now);
    if (before != nullptr) {
      change.before = before->status;
      change.before_error = MaxError(*before);
    }
    const bool was_unexpected = before != nullptr && FailedOrErred(before->status);
    if (FailedOrErred(now.status) && !was_unexpected) {
      change.kind = ChangeKind::kNewFailure;
    } else if (before == nullptr) {
      continue;  // a new case that passes, xfails or is skipped: nothing to act on
    } else if (was_unexpected &&
               (now.status == CaseStatus::kPass || now.status == CaseStatus::kXfail)) {
      change.kind = ChangeKind::kFix;
    } else if (before->status != now.status) {
      change.kind = ChangeKind::kChangedStatus;
    } else if (change.before_error && change.after_error &&
               ErrorChanged(*change.before_error, *change.after_error)) {
      change.kind = ChangeKind::kChangedError;
    } else {
      continue;
    }
    regression.changes.push_back(std::move(change));
  }
  return regression;
}

}  // namespace shadecheck
