// mutation.json's layout: per shader its counts, score and mutants, or --per-case's kills.
#include "harness/mutate/mutation_report.h"

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "tests/support/temp_folder.h"

namespace shadecheck {
namespace {

using testing::Slurp;

MutantOutcome Outcome(MutantStatus status, std::string description, std::string case_id = {}) {
  MutantOutcome outcome;
  outcome.mutant.file = "phong.frag";
  outcome.mutant.line = 27;
  outcome.mutant.column = 9;
  outcome.mutant.op = "remove-clamp";
  outcome.mutant.description = std::move(description);
  outcome.status = status;
  outcome.case_id = std::move(case_id);
  return outcome;
}

MutationReport OneShader() {
  MutationReport report;
  MutationResult result;
  result.shader = "phong";
  result.cases = 3;
  result.outcomes = {
      Outcome(MutantStatus::kKilled, "line 27: max(0.0, d) → d", "phong/front"),
      Outcome(MutantStatus::kSurvived, "line 30: 16.0 → 16.8"),
      Outcome(MutantStatus::kStillborn, "line 31: vec3 → vec2"),
  };
  report.shaders.push_back(result);
  return report;
}

TEST(MutationReportJson, CountsEveryStatusAndScoresTheScoredOnes) {
  const nlohmann::ordered_json json = MutationReportJson(OneShader());
  EXPECT_EQ(json["schema_version"], kMutationSchemaVersion);
  ASSERT_EQ(json["shaders"].size(), 1u);
  const auto& shader = json["shaders"][0];
  EXPECT_EQ(shader["shader"], "phong");
  EXPECT_EQ(shader["cases"], 3);
  // Every status of the table is counted, zero or not, in the table's order.
  ASSERT_EQ(shader["counts"].size(), std::size(kMutantStatuses));
  auto count = shader["counts"].begin();
  for (const MutantStatusInfo& info : kMutantStatuses) {
    EXPECT_EQ(count.key(), info.name);
    ++count;
  }
  EXPECT_EQ(shader["counts"]["killed"], 1);
  EXPECT_EQ(shader["counts"]["survived"], 1);
  EXPECT_EQ(shader["counts"]["stillborn"], 1);
  EXPECT_EQ(shader["counts"]["equivalent"], 0);
  // The stillborn mutant is not scored: 1 killed of 2.
  EXPECT_DOUBLE_EQ(shader["score"].get<double>(), 0.5);
  ASSERT_EQ(shader["mutants"].size(), 3u);
  EXPECT_EQ(shader["mutants"][0]["case"], "phong/front");
  EXPECT_EQ(shader["mutants"][0]["status"], "killed");
  EXPECT_EQ(shader["mutants"][0]["line"], 27);
  EXPECT_FALSE(shader["mutants"][1].contains("case"));  // only a killed mutant names its case
  EXPECT_FALSE(shader["mutants"][1].contains("gap"));
}

TEST(MutationReportJson, NothingScoredIsANullScore) {
  MutationReport report;
  MutationResult result;
  result.shader = "fog";
  result.outcomes = {Outcome(MutantStatus::kStillborn, "line 1: a → b")};
  report.shaders.push_back(result);
  EXPECT_TRUE(MutationReportJson(report)["shaders"][0]["score"].is_null());
}

TEST(MutationReportJson, PerCaseKillsMarkTheInformationalCases) {
  MutationReport report;
  report.per_case.push_back(
      {.shader = "spot", .mutants = 40, .cases = {{"spot/a", 12}, {"spot/b", 0}},
       .informational = {false, true}});
  const nlohmann::ordered_json json = MutationReportJson(report);
  const auto& shader = json["shaders"][0];
  EXPECT_EQ(shader["mutants"], 40);
  ASSERT_EQ(shader["per_case"].size(), 2u);
  EXPECT_EQ(shader["per_case"][0]["killed"], 12);
  EXPECT_FALSE(shader["per_case"][0]["informational"]);
  EXPECT_TRUE(shader["per_case"][1]["informational"]);
}

TEST(WriteMutationReport, WritesTheFileWithBytesThatAreNotUtf8Replaced) {
  TempFolder folder;
  MutationReport report = OneShader();
  report.shaders[0].outcomes[2].detail = "phong.frag:31: \xff\xfe is not GLSL";
  ASSERT_TRUE(WriteMutationReport(report, folder.root() / "out" / "mutation"));
  const std::string text = Slurp(folder.root() / "out" / "mutation" / kMutationReportFile);
  const auto json = nlohmann::json::parse(text);
  EXPECT_EQ(json["shaders"][0]["mutants"][2]["detail"],
            "phong.frag:31: \xEF\xBF\xBD\xEF\xBF\xBD is not GLSL");
  EXPECT_EQ(text.back(), '\n');
}

TEST(WriteMutationReport, FailsWhereTheFolderCannotBeMade) {
  TempFolder folder;
  const std::filesystem::path file = folder.Write("taken", "a file");
  const Result<void> written = WriteMutationReport(OneShader(), file / "mutation");
  ASSERT_FALSE(written);
  EXPECT_NE(written.error().message.find("taken"), std::string::npos) << written.error().message;
}

}  // namespace
}  // namespace shadecheck
