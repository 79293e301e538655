#include "harness/grade/rubric.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/support/temp_folder.h"

namespace shadecheck {
namespace {

using ::testing::HasSubstr;

const std::vector<std::string> kIds = {"directional/a", "directional/b", "point/a"};

Result<Rubric> Load(const TempFolder& folder, std::string_view text) {
  return LoadRubric(folder.Write("rubric.toml", text), kIds);
}

TEST(Rubric, GroupPointsAreSharedByItsCases) {
  const TempFolder folder;
  auto rubric = Load(folder, "[points]\n\"directional/*\" = 10\n\"point/a\" = 3\n");
  ASSERT_TRUE(rubric) << rubric.error().message;
  const auto points = CasePoints(*rubric, kIds);
  EXPECT_DOUBLE_EQ(points.at("directional/a"), 5.0);
  EXPECT_DOUBLE_EQ(points.at("directional/b"), 5.0);
  EXPECT_DOUBLE_EQ(points.at("point/a"), 3.0);
}

TEST(Rubric, OverlappingGlobsAddUp) {
  const TempFolder folder;
  auto rubric = Load(folder, "[points]\n\"*\" = 3\n\"point/*\" = 2\n");
  ASSERT_TRUE(rubric) << rubric.error().message;
  const auto points = CasePoints(*rubric, kIds);
  EXPECT_DOUBLE_EQ(points.at("directional/a"), 1.0);
  EXPECT_DOUBLE_EQ(points.at("point/a"), 3.0);
}

TEST(Rubric, GlobMatchingNothingIsAnErrorAtItsLine) {
  const TempFolder folder;
  auto rubric = Load(folder, "[points]\n\"directional/*\" = 1\n\"spot/*\" = 2\n");
  ASSERT_FALSE(rubric);
  EXPECT_EQ(rubric.error().message,
            (folder.root() / "rubric.toml").string() + ":3:1: 'spot/*' matches no case");
}

TEST(Rubric, UnknownKeyIsAnErrorAtItsLine) {
  const TempFolder folder;
  auto rubric = Load(folder, "[points]\n\"point/a\" = 1\n[bonus]\nx = 1\n");
  ASSERT_FALSE(rubric);
  EXPECT_EQ(rubric.error().message,
            (folder.root() / "rubric.toml").string() + ":3:2: unknown key 'bonus'");
}

TEST(Rubric, NonPositiveOrTextPointsAreErrors) {
  const TempFolder folder;
  auto zero = Load(folder, "[points]\n\"point/a\" = 0\n");
  ASSERT_FALSE(zero);
  EXPECT_THAT(zero.error().message, HasSubstr(":2:13: points of 'point/a' must be positive"));
  auto text = Load(folder, "[points]\n\"point/a\" = \"ten\"\n");
  ASSERT_FALSE(text);
  EXPECT_THAT(text.error().message,
              HasSubstr(":2:13: points of 'point/a' must be a number, not a string"));
}

// The error of loading `text`, with the rubric file's path left out.
std::string ErrorOf(const TempFolder& folder, std::string_view text) {
  auto rubric = Load(folder, text);
  if (rubric) return "loaded";
  const std::string path = (folder.root() / "rubric.toml").string();
  const std::string& message = rubric.error().message;
  return message.starts_with(path) ? message.substr(path.size()) : message;
}

TEST(Rubric, InfinitePointsAreAnErrorAtThem) {
  const TempFolder folder;
  EXPECT_EQ(ErrorOf(folder, "[points]\n\"point/a\" = inf\n"),
            ":2:13: points of 'point/a' make the rubric's total more than the 1e+09 a rubric may "
            "give");
}

TEST(Rubric, TotalAboveTheCapIsAnErrorAtTheEntryThatPassesIt) {
  const TempFolder folder;
  EXPECT_EQ(ErrorOf(folder, "[points]\n\"point/a\" = 6e8\n\"directional/*\" = 6e8\n"),
            ":3:19: points of 'directional/*' make the rubric's total more than the 1e+09 a "
            "rubric may give");
}

TEST(Rubric, ScoreCountsPassOnly) {
  const auto points = CasePoints(OnePointEach(kIds), kIds);
  std::vector<CaseResult> results(3);
  results[0].id = "directional/a";
  results[0].status = CaseStatus::kPass;
  results[1].id = "directional/b";
  results[1].status = CaseStatus::kTimeout;
  results[2].id = "point/a";
  results[2].status = CaseStatus::kXfail;  // wrong output, as expected: no points
  const Score score = ScoreOf(points, results);
  EXPECT_DOUBLE_EQ(score.earned, 1.0);
  EXPECT_DOUBLE_EQ(score.possible, 3.0);
  EXPECT_EQ(score.counts.at(CaseStatus::kTimeout), 1);
}

const std::vector<std::string> kShaders = {"directional", "point", "spot"};

Result<Rubric> LoadWithShaders(const TempFolder& folder, std::string_view text) {
  return LoadRubric(folder.Write("rubric.toml", text), kIds, kShaders);
}

TEST(Rubric, EveryShaderAcceptsTheLectureAndTheFixedFormulasByDefault) {
  const TempFolder folder;
  auto rubric = LoadWithShaders(folder, "[points]\n\"*\" = 1\n");
  ASSERT_TRUE(rubric) << rubric.error().message;
  EXPECT_THAT(AcceptedFormulas(*rubric, "spot"), ::testing::ElementsAre("as_written", "fixed"));
  EXPECT_FALSE(rubric->initializers_graded);
}

TEST(Rubric, ExactShaderNameBeatsAGlobWrittenBeforeIt) {
  const TempFolder folder;
  auto rubric = LoadWithShaders(folder,
                                "[points]\n\"*\" = 1\n[formulas]\n\"*\" = [\"fixed\"]\n"
                                "spot = [\"as_written\"]\n");
  ASSERT_TRUE(rubric) << rubric.error().message;
  EXPECT_THAT(AcceptedFormulas(*rubric, "spot"), ::testing::ElementsAre("as_written"));
  EXPECT_THAT(AcceptedFormulas(*rubric, "point"), ::testing::ElementsAre("fixed"));
}

TEST(Rubric, UnknownFormulaIsAnErrorAtIt) {
  const TempFolder folder;
  auto rubric = LoadWithShaders(
      folder, "[points]\n\"*\" = 1\n[formulas]\nspot = [\"as_written\", \"corrected\"]\n");
  ASSERT_FALSE(rubric);
  EXPECT_EQ(rubric.error().message, (folder.root() / "rubric.toml").string() +
                                        ":4:23: formulas of 'spot' must each be \"as_written\" "
                                        "or \"fixed\"");
}

TEST(Rubric, TheFormulaAsWrittenMayStillBeCalledLecture) {
  // Rubrics written before report schema 3 name it "lecture": the same formula, once.
  const TempFolder folder;
  auto rubric = LoadWithShaders(folder, "[points]\n\"*\" = 1\n[formulas]\n"
                                        "spot = [\"lecture\", \"fixed\"]\n");
  ASSERT_TRUE(rubric) << rubric.error().message;
  EXPECT_THAT(AcceptedFormulas(*rubric, "spot"), ::testing::ElementsAre("as_written", "fixed"));
  auto twice = LoadWithShaders(folder, "[points]\n\"*\" = 1\n[formulas]\n"
                                       "spot = [\"lecture\", \"as_written\"]\n");
  ASSERT_FALSE(twice);
  EXPECT_THAT(twice.error().message, ::testing::HasSubstr(":4:20: formulas of 'spot': "
                                                          "\"as_written\" twice"));
}

TEST(Rubric, FormulaGlobMatchingNoShaderIsAnErrorAtItsLine) {
  const TempFolder folder;
  auto rubric = LoadWithShaders(folder, "[points]\n\"*\" = 1\n[formulas]\nphong = [\"lecture\"]\n");
  ASSERT_FALSE(rubric);
  EXPECT_EQ(rubric.error().message,
            (folder.root() / "rubric.toml").string() + ":4:1: 'phong' matches no shader");
}

TEST(Rubric, EmptyFormulaListIsAnError) {
  const TempFolder folder;
  auto rubric = LoadWithShaders(folder, "[points]\n\"*\" = 1\n[formulas]\nspot = []\n");
  ASSERT_FALSE(rubric);
  EXPECT_THAT(rubric.error().message,
              HasSubstr(":4:8: formulas of 'spot' must be a non-empty array of"));
}

TEST(Rubric, InitializersAreGradedOrIgnoredAndNothingElse) {
  const TempFolder folder;
  auto graded = LoadWithShaders(folder, "initializers = \"graded\"\n[points]\n\"*\" = 1\n");
  ASSERT_TRUE(graded) << graded.error().message;
  EXPECT_TRUE(graded->initializers_graded);
  auto other = LoadWithShaders(folder, "initializers = \"strict\"\n[points]\n\"*\" = 1\n");
  ASSERT_FALSE(other);
  EXPECT_EQ(other.error().message, (folder.root() / "rubric.toml").string() +
                                       ":1:16: initializers must be \"ignored\" or \"graded\"");
}

TEST(Rubric, GradebookQuotesSubmissionsAndCountsEveryStatus) {
  Score score;
  score.earned = 2.5;
  score.possible = 10;
  score.counts[CaseStatus::kPass] = 2;
  score.counts[CaseStatus::kCrash] = 1;
  Score feedback = score;
  feedback.feedback = {"point: the reference without attenuation (3 of 4 failing cases)",
                       "spot: no single altered term explains it, wrong only in alpha (1 of 1 "
                       "failing cases)"};
  EXPECT_EQ(GradebookCsv({{"a, \"b\"", score}, {"c", feedback}}),
            "submission,score,possible,pass,xfail,fail,error,timeout,crash,missing,feedback\r\n"
            "\"a, \"\"b\"\"\",2.5,10,2,0,0,0,0,1,0,\r\n"
            "c,2.5,10,2,0,0,0,0,1,0,\"point: the reference without attenuation (3 of 4 failing "
            "cases) | spot: no single altered term explains it, wrong only in alpha (1 of 1 "
            "failing cases)\"\r\n");
}

TEST(Rubric, VisibilityIsTheExactIdsThenTheFirstMatchingGlob) {
  const TempFolder folder;
  auto rubric = Load(folder,
                     "[points]\n\"*\" = 3\n[visibility]\n\"directional/*\" = \"after_due_date\"\n"
                     "\"*\" = \"hidden\"\n\"directional/b\" = \"visible\"\n");
  ASSERT_TRUE(rubric) << rubric.error().message;
  EXPECT_EQ(ViewOf(rubric->view, "directional/a").visibility, Visibility::kAfterDueDate);
  EXPECT_EQ(ViewOf(rubric->view, "directional/b").visibility, Visibility::kVisible);
  EXPECT_EQ(ViewOf(rubric->view, "point/a").visibility, Visibility::kHidden);
  const auto none = Load(folder, "[points]\n\"*\" = 3\n");
  ASSERT_TRUE(none) << none.error().message;
  EXPECT_EQ(ViewOf(none->view, "point/a").visibility, Visibility::kVisible);
}

TEST(Rubric, AnUnknownVisibilityOrAGlobMatchingNoCaseIsAnErrorAtItsLine) {
  const TempFolder folder;
  const std::string file = (folder.root() / "rubric.toml").string();
  auto later = Load(folder, "[points]\n\"*\" = 3\n[visibility]\n\"point/a\" = \"later\"\n");
  ASSERT_FALSE(later);
  EXPECT_EQ(later.error().message,
            file +
                ":4:13: visibility of 'point/a' must be \"visible\", \"hidden\", "
                "\"after_due_date\" or \"after_published\"");
  auto spot = Load(folder, "[points]\n\"*\" = 3\n[visibility]\n\"spot/*\" = \"hidden\"\n");
  ASSERT_FALSE(spot);
  EXPECT_EQ(spot.error().message, file + ":4:1: 'spot/*' matches no case");
}

TEST(Rubric, WhatStudentsSeeIsReadWithThePointsAndAMisspeltTableIsAnErrorAtIt) {
  const TempFolder folder;
  auto rubric = Load(folder,
                     "tests = \"per_group\"\n[points]\n\"directional/*\" = 4\n"
                     "[names]\n\"directional/*\" = \"Directional light\"\n"
                     "[images]\n\"point/a\" = []\n");
  ASSERT_TRUE(rubric) << rubric.error().message;
  EXPECT_EQ(GroupPoints(*rubric, kIds)[0].name, "Directional light");
  EXPECT_TRUE(ViewOf(rubric->view, "point/a").images.empty());
  EXPECT_EQ(ErrorOf(folder, "[points]\n\"*\" = 1\n[image]\n\"point/a\" = []\n"),
            ":3:2: unknown key 'image'");
  EXPECT_EQ(ErrorOf(folder, "[points]\n\"*\" = 1\n[names]\n\"point/a\" = \"tab\\there\"\n"),
            ":4:13: name of 'point/a' has the control character U+0009: a name is one line of "
            "text");
}

TEST(Rubric, TestsPerGroupGivesEachEntryItsShares) {
  const TempFolder folder;
  auto rubric =
      Load(folder, "tests = \"per_group\"\n[points]\n\"directional/*\" = 4\n\"*/a\" = 2\n");
  ASSERT_TRUE(rubric) << rubric.error().message;
  EXPECT_TRUE(rubric->tests_per_group);
  const auto groups = GroupPoints(*rubric, kIds);
  ASSERT_EQ(groups.size(), 2u);
  EXPECT_EQ(groups[0].glob, "directional/*");
  EXPECT_EQ(groups[0].shares,
            (std::map<std::string, double>{{"directional/a", 2.0}, {"directional/b", 2.0}}));
  EXPECT_EQ(groups[1].shares,
            (std::map<std::string, double>{{"directional/a", 1.0}, {"point/a", 1.0}}));
  auto wrong = Load(folder, "tests = \"per_shader\"\n[points]\n\"*\" = 1\n");
  ASSERT_FALSE(wrong);
  EXPECT_THAT(wrong.error().message,
              HasSubstr(":1:9: tests must be \"per_case\" or \"per_group\""));
}

}  // namespace
}  // namespace shadecheck
