#include "harness/cases/suite_loader.h"

#include <filesystem>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/support/temp_folder.h"

namespace shadecheck {
namespace {

namespace fs = std::filesystem;

const fs::path kProject = SHADECHECK_SOURCE_DIR;

// A lecture folder that must not be asked for.
Result<fs::path> NoLecture() { return Fail("error: the lecture folder was asked for"); }

// Suite folder `name` under `scratch`: the lecture's directional shader and its head_on case.
fs::path DirectionalSuite(const TempFolder& scratch, const std::string& name) {
  const fs::path suite = scratch.root() / name;
  fs::create_directories(suite / "shaders");
  fs::create_directories(suite / "cases/directional");
  for (const char* file : {"directional.vert", "directional.frag", "directional.toml"}) {
    fs::copy_file(kProject / "shaders" / file, suite / "shaders" / file);
  }
  fs::copy_file(kProject / "cases/directional/head_on.toml",
                suite / "cases/directional/head_on.toml");
  return suite;
}

TEST(SuiteLoader, WithoutSuiteFoldersLoadsTheLectureFolder) {
  auto suite = LoadSuite({}, {}, [] { return Result<fs::path>(kProject); });
  ASSERT_TRUE(suite) << suite.error().message;
  ASSERT_EQ(suite->parts.size(), 1u);
  EXPECT_EQ(suite->parts.front().shaders, (kProject / "shaders").lexically_normal());
  EXPECT_EQ(suite->parts.front().prefix, "");
  EXPECT_TRUE(suite->bindings.contains("directional"));
  EXPECT_FALSE(suite->cases.empty());
}

TEST(SuiteLoader, TheLectureFoldersErrorIsTheLoadsError) {
  auto suite = LoadSuite({}, {}, NoLecture);
  ASSERT_FALSE(suite);
  EXPECT_EQ(suite.error().message, "error: the lecture folder was asked for");
}

TEST(SuiteLoader, ASuiteFolderOfOnesOwnDoesNotAskForTheLectureFolder) {
  const TempFolder scratch;
  const SuiteChoice choice{{DirectionalSuite(scratch, "mine").string()}, ""};
  auto suite = LoadSuite(choice, {}, NoLecture);
  ASSERT_TRUE(suite) << suite.error().message;
  ASSERT_EQ(suite->cases.size(), 1u);
  EXPECT_EQ(suite->cases.front().id, "directional/head_on");
  EXPECT_EQ(suite->parts.front().name, "mine");
}

TEST(SuiteLoader, SuitesWithTheSameIdsKeepTheirFolderNamesInFront) {
  const TempFolder scratch;
  const SuiteChoice choice{
      {DirectionalSuite(scratch, "a").string(), DirectionalSuite(scratch, "b").string()}, ""};
  auto suite = LoadSuite(choice, {}, NoLecture);
  ASSERT_TRUE(suite) << suite.error().message;
  ASSERT_EQ(suite->cases.size(), 2u);
  EXPECT_EQ(suite->cases[0].id, "a/directional/head_on");
  EXPECT_EQ(suite->cases[1].id, "b/directional/head_on");
  EXPECT_EQ(suite->cases[1].shader, "b/directional");
  EXPECT_TRUE(suite->bindings.contains("a/directional"));
}

TEST(SuiteLoader, ASuiteGivenTwiceIsAnError) {
  const TempFolder scratch;
  const std::string folder = DirectionalSuite(scratch, "mine").string();
  auto suite = LoadSuite({{folder, folder}, ""}, {}, NoLecture);
  ASSERT_FALSE(suite);
  EXPECT_EQ(suite.error().message, "error: " + folder + ": suite given twice");
}

TEST(SuiteLoader, AMissingShaderFolderIsAnError) {
  const TempFolder scratch;
  const std::string missing = (scratch.root() / "nowhere").string();
  auto suite = LoadSuite({}, {missing}, [] { return Result<fs::path>(kProject); });
  ASSERT_FALSE(suite);
  EXPECT_EQ(suite.error().message, "error: " + missing + ": no such shader folder");
}

TEST(SuiteLoader, ShaderFoldersBecomeTheSuitesSourceFolders) {
  auto suite =
      LoadSuite({}, {(kProject / "shaders").string()}, [] { return Result<fs::path>(kProject); });
  ASSERT_TRUE(suite) << suite.error().message;
  ASSERT_EQ(suite->source_folders.size(), 1u);
  EXPECT_EQ(suite->source_folders.front(), kProject / "shaders");
}

}  // namespace
}  // namespace shadecheck
