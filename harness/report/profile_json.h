// The `profile` object of report.json (`run --profile`): where the run's time went, per stage.
#pragma once

#include <nlohmann/json.hpp>

#include "harness/results/case_result.h"

namespace shadecheck {

/// Milliseconds, as a double, of a steady_clock duration.
double Milliseconds(StageTimes::Duration duration);

/// The stages of `times` in milliseconds, keyed `compile_ms` ... `report_ms`, then `sum_ms`.
nlohmann::ordered_json StageTimesJson(const StageTimes& times);

/// The profile of `run`: threads, wall time, the totals and every case's times, in run order.
nlohmann::ordered_json ProfileJson(const RunResult& run);

}  // namespace shadecheck
