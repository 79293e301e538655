// One-key changes of a binding file's [model] table (examples/tutorial-phong's).
#include "harness/cases/binding_edits.h"

#include <set>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace shadecheck {
namespace {

namespace fs = std::filesystem;
const fs::path kProject = SHADECHECK_SOURCE_DIR;

ShaderBinding Tutorial() {
  auto binding = LoadBinding(kProject / "examples/tutorial-phong/shaders/tutorial_phong.toml");
  EXPECT_TRUE(binding) << binding.error().message;
  return binding ? *std::move(binding) : ShaderBinding{};
}

const BindingEdit* Find(const std::vector<BindingEdit>& edits, std::string_view key,
                        std::string_view value) {
  for (const BindingEdit& edit : edits) {
    if (edit.key == key && edit.value == value) return &edit;
  }
  return nullptr;
}

TEST(BindingEdits, EachChangesOneKeyOfTheFormulaToAValueItLoadsWith) {
  const ShaderBinding binding = Tutorial();
  const std::vector<std::string> numbers = {"32", "0.5", "0.1", "16", "32.0"};
  auto edits = OneKeyEdits(binding, numbers);
  ASSERT_TRUE(edits) << edits.error().message;

  const BindingEdit* shininess = Find(*edits, "[model.specular] shininess", "16");
  ASSERT_NE(shininess, nullptr);
  EXPECT_EQ(shininess->was, "32");
  EXPECT_EQ(shininess->where.line, 47);
  EXPECT_EQ(shininess->binding.model->specular.shininess.constant, 16.0);
  // The same float as written, in other spellings, is no change.
  EXPECT_EQ(Find(*edits, "[model.specular] shininess", "32"), nullptr);
  EXPECT_EQ(Find(*edits, "[model.specular] shininess", "32.0"), nullptr);

  const BindingEdit* blinn = Find(*edits, "[model.specular] form", "\"blinn\"");
  ASSERT_NE(blinn, nullptr);
  EXPECT_EQ(blinn->was, "\"phong\"");
  EXPECT_EQ(blinn->binding.model->specular.form, reference::SpecularForm::kBlinn);
  EXPECT_EQ(Find(*edits, "[model.specular] form", "\"phong\""), nullptr) << "the value it has";

  // A key the table leaves out may be written: the saturation, a boolean.
  const BindingEdit* saturate = Find(*edits, "[model] saturate", "true");
  ASSERT_NE(saturate, nullptr);
  EXPECT_EQ(saturate->was, "");
  EXPECT_TRUE(saturate->binding.model->saturate);

  // A change the reader refuses is not made: eye space keeps a world-space normal matrix.
  EXPECT_EQ(Find(*edits, "[model] space", "\"eye\""), nullptr);
  // Nothing outside the formula: no part the table has not, no uniform bound elsewhere.
  std::set<std::string> keys;
  for (const BindingEdit& edit : *edits) {
    keys.insert(edit.key);
    EXPECT_TRUE(edit.key.starts_with("[model")) << edit.key;
    EXPECT_EQ(edit.binding.uniforms, binding.uniforms) << edit.key;
    EXPECT_EQ(edit.where.path, binding.path) << edit.key;
  }
  EXPECT_FALSE(keys.contains("[model.fog] kind"));
}

TEST(BindingEdits, ABindingFileThatNoLongerReadsIsAnErrorNamingIt) {
  ShaderBinding binding = Tutorial();
  binding.path = (kProject / "tests/no-such-binding.toml").string();
  auto edits = OneKeyEdits(binding, {});
  ASSERT_FALSE(edits);
  EXPECT_THAT(edits.error().message, ::testing::HasSubstr("no-such-binding.toml"));
}

}  // namespace
}  // namespace shadecheck
