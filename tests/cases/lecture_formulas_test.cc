// The lecture's formulas built into the binary: the ten [model] tables of shaders/*.toml, by name.
#include "harness/cases/lecture_formulas.h"

#include <algorithm>
#include <filesystem>
#include <string_view>

#include <gtest/gtest.h>

#include "harness/cases/binding.h"

namespace shadecheck {
namespace {

const std::filesystem::path kShadersDir = std::filesystem::path(SHADECHECK_SOURCE_DIR) / "shaders";

TEST(LectureFormulas, AreTheShadersFilesModelTables) {
  // The [model] tables of shaders/*.toml, read from the files, equal the copies built into the
  // binary that `model = "NAME"` reads.
  auto bindings = LoadBindings(kShadersDir);
  ASSERT_TRUE(bindings) << bindings.error().message;
  int lecture = 0;
  for (const std::string_view name : LectureCompositionNames()) {
    SCOPED_TRACE(name);
    const auto binding = bindings->find(name);
    ASSERT_NE(binding, bindings->end());
    ASSERT_TRUE(binding->second.model);
    const std::optional<reference::Composition> built_in = LectureComposition(name);
    ASSERT_TRUE(built_in);
    EXPECT_TRUE(*binding->second.model == *built_in);
    EXPECT_EQ(built_in->name, name);
    ++lecture;
  }
  EXPECT_EQ(lecture, 10);
}

TEST(LectureFormulas, NamesAreSortedAndEachFindsItsOwn) {
  const auto names = LectureCompositionNames();
  EXPECT_TRUE(std::is_sorted(names.begin(), names.end()));
  EXPECT_TRUE(std::adjacent_find(names.begin(), names.end()) == names.end());
  EXPECT_NE(std::find(names.begin(), names.end(), "phong"), names.end());
  EXPECT_NE(std::find(names.begin(), names.end(), "fog"), names.end());
}

TEST(LectureFormulas, AnotherNameHasNone) {
  EXPECT_FALSE(LectureComposition("glow"));
  EXPECT_FALSE(LectureComposition(""));
  EXPECT_FALSE(LectureComposition("Phong"));  // names are exact
  EXPECT_FALSE(LectureComposition("phong.toml"));
}

}  // namespace
}  // namespace shadecheck
