#include "harness/report/profile_json.h"

#include <chrono>

namespace shadecheck {

double Milliseconds(StageTimes::Duration duration) {
  return std::chrono::duration<double, std::milli>(duration).count();
}

nlohmann::ordered_json StageTimesJson(const StageTimes& times) {
  nlohmann::ordered_json out;
  out["compile_ms"] = Milliseconds(times.compile);
  out["setup_ms"] = Milliseconds(times.setup);
  out["render_ms"] = Milliseconds(times.render);
  out["readback_ms"] = Milliseconds(times.readback);
  out["reference_ms"] = Milliseconds(times.reference);
  out["compare_ms"] = Milliseconds(times.compare);
  out["report_ms"] = Milliseconds(times.report);
  out["sum_ms"] = Milliseconds(times.Sum());
  return out;
}

nlohmann::ordered_json ProfileJson(const RunResult& run) {
  nlohmann::ordered_json profile;
  profile["threads"] = run.threads;
  profile["wall_ms"] = Milliseconds(run.wall);
  profile["totals"] = StageTimesJson(run.totals);
  nlohmann::ordered_json cases = nlohmann::ordered_json::array();
  for (const CaseResult& result : run.cases) {
    nlohmann::ordered_json entry;
    entry["id"] = result.id;
    entry.update(StageTimesJson(result.times));
    cases.push_back(std::move(entry));
  }
  profile["cases"] = std::move(cases);
  return profile;
}

}  // namespace shadecheck
