#include "harness/report/profile_json.h"

#include <chrono>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "harness/report/report_writer.h"

namespace shadecheck {
namespace {

using std::chrono::microseconds;
using std::chrono::milliseconds;

RunResult TwoCaseRun() {
  RunResult run;
  run.threads = 2;
  run.wall = milliseconds(40);
  for (const char* id : {"a/one", "a/two"}) {
    CaseResult result;
    result.id = id;
    result.status = CaseStatus::kPass;
    result.times.compile = milliseconds(3);
    result.times.setup = microseconds(250);
    result.times.render = milliseconds(2);
    result.times.readback = microseconds(500);
    result.times.reference = milliseconds(10);
    result.times.compare = milliseconds(4);
    result.times.report = microseconds(125);
    run.totals += result.times;
    run.cases.push_back(result);
  }
  return run;
}

TEST(ProfileJson, StageTimesAreMillisecondsInStageOrderWithTheirSum) {
  const nlohmann::ordered_json json = StageTimesJson(TwoCaseRun().cases[0].times);
  std::vector<std::string> keys;
  for (const auto& [key, value] : json.items()) keys.push_back(key);
  EXPECT_EQ(keys, (std::vector<std::string>{"compile_ms", "setup_ms", "render_ms", "readback_ms",
                                            "reference_ms", "compare_ms", "report_ms", "sum_ms"}));
  EXPECT_DOUBLE_EQ(json["setup_ms"].get<double>(), 0.25);
  EXPECT_DOUBLE_EQ(json["sum_ms"].get<double>(), 3 + 0.25 + 2 + 0.5 + 10 + 4 + 0.125);
}

TEST(ProfileJson, HoldsThreadsWallTotalsAndEveryCase) {
  const nlohmann::ordered_json json = ProfileJson(TwoCaseRun());
  EXPECT_EQ(json["threads"], 2);
  EXPECT_DOUBLE_EQ(json["wall_ms"].get<double>(), 40.0);
  EXPECT_DOUBLE_EQ(json["totals"]["reference_ms"].get<double>(), 20.0);
  EXPECT_DOUBLE_EQ(json["totals"]["sum_ms"].get<double>(), 2 * 19.875);
  ASSERT_EQ(json["cases"].size(), 2u);
  EXPECT_EQ(json["cases"][1]["id"], "a/two");
  EXPECT_DOUBLE_EQ(json["cases"][1]["compare_ms"].get<double>(), 4.0);
}

TEST(ProfileJson, TheReportCarriesItOnlyWhenProfiled) {
  RunResult run = TwoCaseRun();
  EXPECT_FALSE(ReportJson(run).contains("profile"));
  run.profiled = true;
  const nlohmann::ordered_json report = ReportJson(run);
  ASSERT_TRUE(report.contains("profile"));
  EXPECT_EQ(report["profile"], ProfileJson(run));
}

}  // namespace
}  // namespace shadecheck
