// `run --profile` and `run --threads`, and `dump`, through the real binary.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/support/cli_runner.h"
#include "tests/support/temp_folder.h"

namespace shadecheck {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;
using testing::Quote;
using testing::RunShadecheck;
using testing::Slurp;

constexpr const char* kFilter = "'directional/elevation*'";

TEST(RunProfile, PrintsEveryStageAndWritesTheProfileIntoTheReport) {
  const TempFolder scratch;
  const auto outcome =
      RunShadecheck(scratch.root(), std::string("run --profile --threads 2 --filter ") + kFilter +
                                        " --report-dir " + Quote(scratch.root().string()));
  ASSERT_EQ(outcome.exit_code, 0) << outcome.out << outcome.err;
  for (const char* stage : {"compile", "setup", "render", "readback", "reference", "compare",
                            "report", "sum", "harness overhead", "peak resident memory"}) {
    EXPECT_THAT(outcome.out, HasSubstr(stage));
  }
  EXPECT_THAT(outcome.out, HasSubstr("2 reference threads"));
  const auto report = nlohmann::json::parse(Slurp(scratch.root() / "report.json"));
  ASSERT_TRUE(report.contains("profile"));
  const auto& profile = report["profile"];
  EXPECT_EQ(profile["threads"], 2);
  ASSERT_EQ(profile["cases"].size(), report["cases"].size());
  double reference = 0.0;
  for (const auto& entry : profile["cases"]) reference += entry["reference_ms"].get<double>();
  EXPECT_NEAR(profile["totals"]["reference_ms"].get<double>(), reference, 1e-6 * reference);
  EXPECT_GT(profile["totals"]["reference_ms"].get<double>(), 0.0);
}

TEST(RunProfile, WithoutTheFlagTheReportHasNoTimes) {
  const TempFolder scratch;
  const auto outcome =
      RunShadecheck(scratch.root(), std::string("run --filter ") + kFilter + " --report-dir " +
                                        Quote(scratch.root().string()));
  ASSERT_EQ(outcome.exit_code, 0) << outcome.out << outcome.err;
  EXPECT_THAT(outcome.out, Not(HasSubstr("harness overhead")));
  EXPECT_THAT(Slurp(scratch.root() / "report.json"), Not(HasSubstr("\"profile\"")));
}

TEST(Dump, PrintsTheCaseAsOneJsonLine) {
  const TempFolder scratch;
  const auto outcome =
      RunShadecheck(scratch.root(), "dump --probes 9 'directional/elevation[light.elevation=40]'");
  ASSERT_EQ(outcome.exit_code, 0) << outcome.err;
  const auto dumped = nlohmann::json::parse(outcome.out);
  EXPECT_EQ(dumped["id"], "directional/elevation[light.elevation=40]");
  EXPECT_EQ(dumped["unsupported"], "");
  EXPECT_EQ(dumped["width"], 96);
  EXPECT_EQ(dumped["probes"].size(), 9u);
  EXPECT_EQ(dumped["vertices"].size(), 8u * 8u * 6u);  // 8 x 8 cells, two triangles each
  EXPECT_THAT(dumped["vertex_source"].get<std::string>(), HasSubstr("#version"));
}

TEST(Dump, AnUnknownIdIsBadInput) {
  const TempFolder scratch;
  const auto outcome = RunShadecheck(scratch.root(), "dump 'directional/no_such_case'");
  EXPECT_EQ(outcome.exit_code, 2);
  EXPECT_THAT(outcome.err, HasSubstr("no case 'directional/no_such_case'"));
}

}  // namespace
}  // namespace shadecheck
