#include "harness/grade/student_view.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/support/temp_folder.h"

namespace shadecheck {
namespace {

using ::testing::ElementsAre;

const std::vector<std::string> kIds = {"directional/a", "directional/b", "point/a"};
const std::vector<std::string> kPointsKeys = {"directional/*", "point/a"};

// The rules `text` gives, or the error with the file's path left out.
Result<StudentViewRules> Read(const TempFolder& folder, std::string_view text) {
  const auto file = folder.Write("rubric.toml", text);
  auto root = ParseTomlFile(file);
  if (!root) return std::unexpected(root.error());
  auto rules = ReadStudentViewRules(file.string(), *root, kIds, kPointsKeys);
  if (rules) return rules;
  std::string message = rules.error().message;
  if (message.starts_with(file.string())) message = message.substr(file.string().size());
  return Fail(message);
}

std::string ErrorOf(const TempFolder& folder, std::string_view text) {
  const auto rules = Read(folder, text);
  return rules ? "read" : rules.error().message;
}

TEST(StudentView, WithoutTablesEveryCaseIsVisibleUnderItsIdWithItsActualImageAndHeatMap) {
  const TempFolder folder;
  const auto rules = Read(folder, "");
  ASSERT_TRUE(rules) << rules.error().message;
  const StudentView view = ViewOf(*rules, "point/a");
  EXPECT_EQ(view.visibility, Visibility::kVisible);
  EXPECT_EQ(view.name, "");
  EXPECT_THAT(view.images, ElementsAre(ImageKind::kActual, ImageKind::kHeatmap));
}

TEST(StudentView, NamesAreTheExactIdThenTheFirstMatchingGlob) {
  const TempFolder folder;
  const auto rules = Read(folder,
                          "[names]\n\"directional/*\" = \"Directional light\"\n"
                          "\"*\" = \"Some light\"\n\"directional/b\" = \"Head on\"\n");
  ASSERT_TRUE(rules) << rules.error().message;
  EXPECT_EQ(ViewOf(*rules, "directional/a").name, "Directional light");
  EXPECT_EQ(ViewOf(*rules, "directional/b").name, "Head on");
  EXPECT_EQ(ViewOf(*rules, "point/a").name, "Some light");
  EXPECT_EQ(NameOf(*rules, "directional/*"), "Directional light");  // the [points] entry's
}

TEST(StudentView, NamesWithQuotesAndUnicodeAreKeptAsWritten) {
  const TempFolder folder;
  const auto rules = Read(folder, "[names]\n\"point/a\" = 'Phong \"sharp\" \\ — Lumière ✓ 光'\n");
  ASSERT_TRUE(rules) << rules.error().message;
  EXPECT_EQ(ViewOf(*rules, "point/a").name, "Phong \"sharp\" \\ — Lumière ✓ 光");
}

TEST(StudentView, ANameWithAControlCharacterIsAnErrorAtIt) {
  const TempFolder folder;
  // TOML escapes of a C0 control, a C1 control and a line separator, and the code point named.
  for (const auto& [escape, code] :
       {std::pair{"\\n", "U+000A"}, std::pair{"\\u0007", "U+0007"}, std::pair{"\\u0085", "U+0085"},
        std::pair{"\\u2028", "U+2028"}}) {
    EXPECT_EQ(ErrorOf(folder, std::string("[names]\n\"point/a\" = \"a") + escape + "b\"\n"),
              std::string(":2:13: name of 'point/a' has the control character ") + code +
                  ": a name is one line of text");
  }
}

TEST(StudentView, ANameMustBeANonEmptyStringOfAtMostTheLimit) {
  const TempFolder folder;
  EXPECT_EQ(ErrorOf(folder, "[names]\n\"point/a\" = 3\n"),
            ":2:13: name of 'point/a' must be a string, not an integer");
  EXPECT_EQ(ErrorOf(folder, "[names]\n\"point/a\" = \"\"\n"),
            ":2:13: name of 'point/a' must not be empty");
  EXPECT_EQ(ErrorOf(folder, "[names]\n\"point/a\" = \"" + std::string(201, 'n') + "\"\n"),
            ":2:13: name of 'point/a' has 201 bytes, more than the 200 a name may have");
}

TEST(StudentView, ANamesGlobMustMatchACaseOrAPointsKey) {
  const TempFolder folder;
  EXPECT_EQ(ErrorOf(folder, "[names]\n\"spot/*\" = \"Spot\"\n"),
            ":2:1: 'spot/*' matches no case or [points] key");
  EXPECT_EQ(ErrorOf(folder, "names = \"Spot\"\n"),
            ":1:9: 'names' must be a table of \"glob\" = \"name\"");
}

TEST(StudentView, ImagesListWhichOfAFailingCasesImagesStudentsSee) {
  const TempFolder folder;
  const auto rules = Read(folder,
                          "[images]\n\"directional/*\" = []\n"
                          "\"point/a\" = [\"heatmap\", \"expected\"]\n");
  ASSERT_TRUE(rules) << rules.error().message;
  EXPECT_THAT(ViewOf(*rules, "directional/a").images, ElementsAre());
  EXPECT_THAT(ViewOf(*rules, "point/a").images,
              ElementsAre(ImageKind::kHeatmap, ImageKind::kExpected));
}

TEST(StudentView, AnUnknownImageKindOrOneGivenTwiceIsAnErrorAtIt) {
  const TempFolder folder;
  EXPECT_EQ(ErrorOf(folder, "[images]\n\"point/a\" = [\"actual\", \"diff\"]\n"),
            ":2:24: images of 'point/a' must each be \"expected\", \"actual\" or \"heatmap\"");
  EXPECT_EQ(ErrorOf(folder, "[images]\n\"point/a\" = [\"actual\", \"actual\"]\n"),
            ":2:24: images of 'point/a': \"actual\" twice");
  EXPECT_EQ(ErrorOf(folder, "[images]\n\"point/a\" = true\n"),
            ":2:13: images of 'point/a' must be an array of \"expected\", \"actual\" or "
            "\"heatmap\" (empty: none)");
  EXPECT_EQ(ErrorOf(folder, "[images]\n\"spot/*\" = []\n"), ":2:1: 'spot/*' matches no case");
}

}  // namespace
}  // namespace shadecheck
