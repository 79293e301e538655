#include "harness/grade/platform_results.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "tests/support/noise_png.h"
#include "tests/support/temp_folder.h"

namespace shadecheck {
namespace {

using Json = nlohmann::json;
using ::testing::HasSubstr;
using ::testing::Not;

ReportCase Case(const std::string& id, CaseStatus status, double points,
                const std::string& message = "") {
  ReportCase reported;
  reported.result.id = id;
  reported.result.submission = "alice";
  reported.result.shader = id.substr(0, id.find('/'));
  reported.result.description = "the case " + id;
  reported.result.status = status;
  reported.result.message = message;
  reported.points = points;
  return reported;
}

// alice: one case passed (2 points), one failed with feedback (3), one hidden and failed (5).
Report AliceReport() {
  Report report;
  report.graded = true;
  report.cases.push_back(Case("phong/basic", CaseStatus::kPass, 2));
  report.cases.push_back(
      Case("phong/sharp", CaseStatus::kFail, 3,
           "outside by 0.5 in r at (3, 4)  over 12; closest: twice the exponent"));
  report.cases.push_back(Case("phong/secret", CaseStatus::kFail, 5, "outside by 0.1"));
  return report;
}

PlatformOptions SecretHidden() {
  PlatformOptions options;
  options.views["phong/secret"].visibility = Visibility::kAfterDueDate;
  options.execution_seconds = 3.6;
  return options;
}

TEST(PlatformResults, GradescopeHasTheGradebookScoreAndOneTestPerCase) {
  const Json json =
      Json::parse(PlatformResultsJson(Platform::kGradescope, AliceReport(), SecretHidden()));
  EXPECT_EQ(json["score"], 2.0);
  EXPECT_EQ(json["execution_time"], 4);
  EXPECT_EQ(json["stdout_visibility"], "hidden");
  ASSERT_EQ(json["tests"].size(), 3u);
  EXPECT_EQ(json["tests"][0]["name"], "phong/basic");
  EXPECT_EQ(json["tests"][0]["status"], "passed");
  EXPECT_EQ(json["tests"][0]["score"], 2.0);
  EXPECT_EQ(json["tests"][1]["status"], "failed");
  EXPECT_EQ(json["tests"][1]["score"], 0.0);
  EXPECT_EQ(json["tests"][1]["max_score"], 3.0);
  EXPECT_EQ(json["tests"][1]["output"],
            "fail: outside by 0.5 in r at (3, 4)  over 12; closest: twice the exponent");
  EXPECT_EQ(json["tests"][1]["tags"], Json::array({"phong"}));
  EXPECT_EQ(json["tests"][2]["visibility"], "after_due_date");
  EXPECT_EQ(json["output"], "Score 2 / 10 (1 passed, 2 fail)");
}

TEST(PlatformResults, TestScoresAddUpToTheScoreExactlyAsThePlatformsAddThem) {
  // 27 cases sharing 10 points, 0.37037... each: rounded alone they sum to 9.99999.
  Report report;
  for (int i = 0; i < 27; ++i) {
    report.cases.push_back(Case("phong/c" + std::to_string(i),
                                i % 5 == 4 ? CaseStatus::kFail : CaseStatus::kPass, 10.0 / 27));
  }
  const Json gradescope = Json::parse(PlatformResultsJson(Platform::kGradescope, report, {}));
  const Json classroom = Json::parse(PlatformResultsJson(Platform::kClassroom, report, {}));
  double earned = 0.0;
  double possible = 0.0;
  double classroom_earned = 0.0;
  for (std::size_t i = 0; i < 27; ++i) {
    earned += gradescope["tests"][i]["score"].get<double>();
    possible += gradescope["tests"][i]["max_score"].get<double>();
    classroom_earned += classroom["tests"][i]["score"].get<double>();
  }
  EXPECT_EQ(earned, gradescope["score"].get<double>());
  EXPECT_EQ(gradescope["score"].get<double>(), 8.148148);  // 22 of 27 passed
  EXPECT_EQ(possible, 10.0);
  EXPECT_EQ(classroom_earned, 8.148148);
  EXPECT_EQ(classroom["max_score"], 10.0);
}

TEST(PlatformResults, PerGroupATestIsARubricEntryPassedWhenAllItsCasesPass) {
  Report report = AliceReport();  // phong/basic passes (2), phong/sharp (3) and secret (5) fail
  PlatformOptions options = SecretHidden();
  options.groups = {{"phong/basic", {{"phong/basic", 2.0}}},
                    {"phong/s*", {{"phong/sharp", 3.0}, {"phong/secret", 5.0}}}};
  const Json gradescope = Json::parse(PlatformResultsJson(Platform::kGradescope, report, options));
  ASSERT_EQ(gradescope["tests"].size(), 2u);
  EXPECT_EQ(gradescope["tests"][0]["name"], "phong/basic");
  EXPECT_EQ(gradescope["tests"][0]["status"], "passed");
  EXPECT_EQ(gradescope["tests"][0]["score"], 2.0);
  EXPECT_EQ(gradescope["tests"][1]["name"], "phong/s*");
  EXPECT_EQ(gradescope["tests"][1]["max_score"], 8.0);
  EXPECT_EQ(gradescope["tests"][1]["score"], 0.0);
  EXPECT_EQ(gradescope["tests"][1]["visibility"], "after_due_date");  // its most hidden case's
  EXPECT_EQ(gradescope["tests"][1]["output"],
            "0 of 2 cases passed\nphong/sharp: fail: outside by 0.5 in r at (3, 4)  over 12; "
            "closest: twice the exponent\nphong/secret: fail: outside by 0.1");
  EXPECT_EQ(gradescope["score"], 2.0);
  const Json classroom = Json::parse(PlatformResultsJson(Platform::kClassroom, report, options));
  EXPECT_EQ(classroom["tests"][1]["status"], "fail");
  EXPECT_EQ(classroom["tests"][1]["name"], "hidden case");
}

TEST(PlatformResults, PrairieLearnScoreIsTheShareAndHiddenCasesKeepOnlyTheirPoints) {
  const Json json =
      Json::parse(PlatformResultsJson(Platform::kPrairieLearn, AliceReport(), SecretHidden()));
  EXPECT_EQ(json["gradable"], true);
  EXPECT_DOUBLE_EQ(json["score"].get<double>(), 0.2);
  ASSERT_EQ(json["tests"].size(), 3u);
  EXPECT_EQ(json["tests"][1]["max_points"], 3.0);
  EXPECT_EQ(json["tests"][1]["description"], "the case phong/sharp");
  EXPECT_EQ(json["tests"][2]["name"], "hidden case");
  EXPECT_EQ(json["tests"][2]["message"], "");
  EXPECT_EQ(json["tests"][2]["max_points"], 5.0);
}

TEST(PlatformResults, PrairieLearnCallsASubmissionWhereNothingRanUngradable) {
  Report report;
  report.cases.push_back(
      Case("phong/basic", CaseStatus::kError, 2, "alice/phong.frag:3: error: syntax error"));
  report.cases.push_back(Case("flat/basic", CaseStatus::kMissing, 2, "no flat.frag"));
  const Json json = Json::parse(PlatformResultsJson(Platform::kPrairieLearn, report, {}));
  EXPECT_EQ(json["gradable"], false);
  EXPECT_EQ(json["score"], 0.0);
  EXPECT_EQ(json["format_errors"],
            Json::array({"alice/phong.frag:3: error: syntax error", "no flat.frag"}));
}

// `report`'s failing cases get an actual image and a heat map of noise, `side` pixels square,
// under `folder`/images.
void AddNoiseImages(Report& report, const TempFolder& folder, int side) {
  std::uint32_t seed = 1;
  for (ReportCase& c : report.cases) {
    if (c.result.status == CaseStatus::kPass) continue;
    const std::string stem = "images/" + c.result.id.substr(c.result.id.find('/') + 1);
    for (std::string* file : {&c.images.actual, &c.images.heatmap}) {
      *file = stem + (file == &c.images.actual ? ".actual.png" : ".heatmap.png");
      WriteNoisePng(folder.root() / *file, side, side, seed++);
    }
    c.images.expected = stem + ".expected.png";
    WriteNoisePng(folder.root() / c.images.expected, side, side, seed++);
  }
}

// AliceReport with noise images under `folder`, and SecretHidden's options reading them.
std::pair<Report, PlatformOptions> AliceWithImages(const TempFolder& folder) {
  Report report = AliceReport();
  AddNoiseImages(report, folder, 8);
  PlatformOptions options = SecretHidden();
  options.report_dir = folder.root();
  return {std::move(report), std::move(options)};
}

// Every string of `json`, keys and values, joined: what a student could read in it.
std::string AllText(const Json& json) {
  if (json.is_string()) return json.get<std::string>() + "\n";
  std::string text;
  if (json.is_object()) {
    for (const auto& [key, value] : json.items()) text += key + "\n" + AllText(value);
  } else if (json.is_array()) {
    for (const Json& value : json) text += AllText(value);
  }
  return text;
}

TEST(PlatformResults, PrairieLearnImagesOverItsLimitAreShrunkAndTheFileStaysValid) {
  const TempFolder folder;
  Report report;
  report.cases.push_back(Case("phong/a", CaseStatus::kFail, 1, "outside"));
  report.cases.push_back(Case("phong/b", CaseStatus::kFail, 1, "outside"));
  AddNoiseImages(report, folder, 256);  // 4 shown images of 350 KB in base64: 1.4 MB
  PlatformOptions options;
  options.report_dir = folder.root();
  const std::string text = PlatformResultsJson(Platform::kPrairieLearn, report, options);
  EXPECT_LE(text.size(), kPrairieLearnMaxBytes);
  EXPECT_GT(text.size(), kPrairieLearnMaxBytes / 4);  // shrunk, not left out
  const Json json = Json::parse(text);
  for (const std::size_t test : {0u, 1u}) {
    ASSERT_EQ(json["tests"][test]["images"].size(), 2u);
    EXPECT_EQ(json["tests"][test]["images"][0]["label"], "actual");
    EXPECT_EQ(json["tests"][test]["images"][1]["label"], "heat map");
    EXPECT_THAT(json["tests"][test]["message"].get<std::string>(),
                HasSubstr("(images shown at 1/2 of their width and height"));
  }
  EXPECT_THAT(json["message"].get<std::string>(), HasSubstr("4 images shown at down to 1/2"));
}

TEST(PlatformResults, AHiddenTestShowsNeitherItsNameNorItsImages) {
  const TempFolder folder;
  auto [report, options] = AliceWithImages(folder);
  options.views["phong/secret"].name = "Secret: the grazing light";
  options.views["phong/secret"].images = {ImageKind::kExpected, ImageKind::kActual};
  for (const Platform platform : {Platform::kPrairieLearn, Platform::kClassroom}) {
    const Json json = Json::parse(PlatformResultsJson(platform, report, options));
    EXPECT_EQ(json["tests"][2]["name"], "hidden case");
    const std::string text = AllText(json);
    EXPECT_THAT(text, Not(HasSubstr("secret"))) << PlatformName(platform);
    EXPECT_THAT(text, Not(HasSubstr("grazing"))) << PlatformName(platform);
    EXPECT_FALSE(json["tests"][2].contains("images"));
  }
  // Gradescope hides the test itself, until the due date here; it is sent no image at all.
  const std::string gradescope = PlatformResultsJson(Platform::kGradescope, report, options);
  const Json json = Json::parse(gradescope);
  EXPECT_EQ(json["tests"][2]["visibility"], "after_due_date");
  EXPECT_EQ(json["tests"][2]["name"], "Secret: the grazing light");
  EXPECT_THAT(gradescope, Not(HasSubstr("data:")));
}

TEST(PlatformResults, AGroupWithAHiddenCaseIsHiddenWithItsImages) {
  const TempFolder folder;
  auto [report, options] = AliceWithImages(folder);
  options.groups = {
      {"phong/basic", {{"phong/basic", 2.0}}, "Basic"},
      {"phong/s*", {{"phong/sharp", 3.0}, {"phong/secret", 5.0}}, "Sharp and secret"}};
  const Json json = Json::parse(PlatformResultsJson(Platform::kPrairieLearn, report, options));
  EXPECT_EQ(json["tests"][0]["name"], "Basic");
  EXPECT_EQ(json["tests"][1]["name"], "hidden case");
  EXPECT_FALSE(json["tests"][1].contains("images"));
  EXPECT_THAT(AllText(json), Not(HasSubstr("phong/s")));
}

TEST(PlatformResults, RubricNamesNameTheTestsOnEveryPlatformAsWritten) {
  Report report = AliceReport();
  PlatformOptions options;
  const std::string name = "Phong \"sharp\" \\ — Lumière ✓ 光";
  options.views["phong/sharp"].name = name;
  for (const Platform platform :
       {Platform::kGradescope, Platform::kPrairieLearn, Platform::kClassroom}) {
    const Json json = Json::parse(PlatformResultsJson(platform, report, options));
    EXPECT_EQ(json["tests"][0]["name"], "phong/basic") << PlatformName(platform);
    EXPECT_EQ(json["tests"][1]["name"], name) << PlatformName(platform);
  }
  // Per group: the group's name, and its failing cases listed by theirs.
  options.groups = {{"phong/*", {{"phong/basic", 2.0}, {"phong/sharp", 3.0}}, "Phong"}};
  const Json grouped = Json::parse(PlatformResultsJson(Platform::kGradescope, report, options));
  EXPECT_EQ(grouped["tests"][0]["name"], "Phong");
  EXPECT_THAT(grouped["tests"][0]["output"].get<std::string>(), HasSubstr("\n" + name + ": fail"));
}

TEST(PlatformResults, TheRubricChoosesWhichImagesAPrairieLearnTestShows) {
  const TempFolder folder;
  auto [report, options] = AliceWithImages(folder);
  options.views.clear();
  options.views["phong/sharp"].images = {ImageKind::kExpected};
  options.views["phong/secret"].images = {};
  const Json json = Json::parse(PlatformResultsJson(Platform::kPrairieLearn, report, options));
  ASSERT_EQ(json["tests"][1]["images"].size(), 1u);
  EXPECT_EQ(json["tests"][1]["images"][0]["label"], "expected");
  EXPECT_FALSE(json["tests"][2].contains("images"));
}

TEST(PlatformResults, MessagesWithControlCharactersOrBytesThatAreNotUtf8StayValidJson) {
  Report report;
  report.cases.push_back(Case("phong/basic", CaseStatus::kError, 2,
                              "alice/phong.frag:3: error: '\xff\xfe' : unexpected \x01\x1b[0m"));
  report.cases.push_back(Case("phong/sharp", CaseStatus::kFail, 1, "outside"));
  for (const Platform platform :
       {Platform::kGradescope, Platform::kPrairieLearn, Platform::kClassroom}) {
    const std::string text = PlatformResultsJson(platform, report, {});
    EXPECT_TRUE(Json::accept(text)) << PlatformName(platform);
  }
}

TEST(PlatformResults, ClassroomStatusesAndMaxScore) {
  Report report = AliceReport();
  report.cases.push_back(Case("flat/basic", CaseStatus::kTimeout, 1, "timed out"));
  const Json json = Json::parse(PlatformResultsJson(Platform::kClassroom, report, {}));
  EXPECT_EQ(json["version"], 1);
  EXPECT_EQ(json["status"], "fail");
  EXPECT_EQ(json["max_score"], 11.0);
  ASSERT_EQ(json["tests"].size(), 4u);
  EXPECT_EQ(json["tests"][0]["status"], "pass");
  EXPECT_EQ(json["tests"][1]["status"], "fail");
  EXPECT_EQ(json["tests"][3]["status"], "error");
}

TEST(PlatformResults, AReportWithoutPointsHasAFiniteScoreEverywhere) {
  Report report;
  report.cases.push_back(Case("phong/basic", CaseStatus::kPass, 0));
  for (const Platform platform :
       {Platform::kGradescope, Platform::kPrairieLearn, Platform::kClassroom}) {
    const std::string text = PlatformResultsJson(platform, report, {});
    EXPECT_EQ(text.find("null"), std::string::npos) << text;
    EXPECT_EQ(text.find("nan"), std::string::npos) << text;
    EXPECT_TRUE(Json::accept(text)) << text;
  }
}

TEST(PlatformResults, AFailureFileIsValidAndScoresNothing) {
  const Json gradescope =
      Json::parse(PlatformFailureJson(Platform::kGradescope, "no shader \"x\"\nat all"));
  EXPECT_EQ(gradescope["score"], 0.0);
  EXPECT_EQ(gradescope["output"], "no shader \"x\"\nat all");
  const Json prairielearn = Json::parse(PlatformFailureJson(Platform::kPrairieLearn, "why"));
  EXPECT_EQ(prairielearn["gradable"], false);
  const Json classroom = Json::parse(PlatformFailureJson(Platform::kClassroom, "why"));
  EXPECT_EQ(classroom["status"], "error");
}

TEST(PlatformResults, NamesRoundTrip) {
  for (const Platform platform :
       {Platform::kGradescope, Platform::kPrairieLearn, Platform::kClassroom}) {
    EXPECT_EQ(ParsePlatform(PlatformName(platform)), platform);
  }
  EXPECT_EQ(ParsePlatform("moodle"), std::nullopt);
  EXPECT_EQ(ParseVisibility("after_published"), Visibility::kAfterPublished);
  EXPECT_EQ(ParseVisibility("later"), std::nullopt);
}

}  // namespace
}  // namespace shadecheck
