// The binding doctor: when a suite's own shader fails its cases, it names the key of the binding
// file whose change makes the case pass, on the real renderer (examples/tutorial-phong with one
// key of its [model] table written wrong).
#include "harness/runner/binding_doctor.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "harness/cases/suite_loader.h"
#include "tests/support/gl_session.h"
#include "tests/support/temp_folder.h"

namespace shadecheck {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;
using testing::Replaced;
using testing::Slurp;

const fs::path kProject = SHADECHECK_SOURCE_DIR;
const fs::path kExample = kProject / "examples" / "tutorial-phong";

/// A copy of examples/tutorial-phong whose binding file has each `from` replaced by its `to`.
fs::path TutorialWith(const TempFolder& scratch,
                      const std::vector<std::pair<std::string, std::string>>& changes) {
  for (const auto& entry : fs::recursive_directory_iterator(kExample)) {
    if (!entry.is_regular_file()) continue;
    const fs::path relative = fs::relative(entry.path(), kExample);
    std::string text = Slurp(entry.path());
    if (relative == fs::path("shaders/tutorial_phong.toml")) {
      for (const auto& [from, to] : changes) {
        const std::string changed = Replaced(text, from, to);
        EXPECT_NE(changed, text) << "the binding file has no " << from;
        text = changed;
      }
    }
    scratch.Write("suite/" + relative.string(), text);
  }
  return scratch.root() / "suite";
}

Suite Load(const fs::path& folder, const std::vector<std::string>& shaders = {}) {
  auto suite = LoadSuite(SuiteChoice{{folder.string()}, ""}, shaders,
                         [] { return Result<fs::path>(kProject); });
  EXPECT_TRUE(suite) << suite.error().message;
  return suite ? *std::move(suite) : Suite{};
}

/// Each failing case's id and what the doctor says of it, in run order.
std::vector<std::pair<std::string, std::string>> Diagnoses(const Suite& suite) {
  Runner runner(testing::TheCompiler(), testing::TheRenderer());
  BindingDoctor doctor(testing::TheCompiler(), testing::TheRenderer(), {Frontend::kSpirv}, false);
  std::vector<std::pair<std::string, std::string>> said;
  std::size_t next = 0;
  runner.Run(suite, [&](CaseResult& result) {
    const CaseSpec& spec = suite.cases[next++];
    if (result.status == CaseStatus::kFail) said.emplace_back(spec.id, doctor.Explain(suite, spec));
  });
  return said;
}

TEST(BindingDoctor, NamesTheNumberTheShaderWritesWhereTheTableHasAnother) {
  const TempFolder scratch;
  const Suite suite = Load(TutorialWith(scratch, {{"shininess = 32", "shininess = 16"}}));
  const auto said = Diagnoses(suite);
  ASSERT_EQ(said.size(), 4u) << "every case shows the highlight";
  for (const auto& [id, text] : said) {
    EXPECT_THAT(text, HasSubstr("the suite's own shader (tutorial_phong.vs, tutorial_phong.fs) "
                                "fails this case, so its binding file likely does not describe "
                                "it: it passes with [model.specular] shininess = 32 ("))
        << id;
    EXPECT_THAT(text, HasSubstr("shaders/tutorial_phong.toml:47:13, now 16)")) << id;
    EXPECT_THAT(text, Not(HasSubstr("[uniforms]"))) << id;
  }
}

TEST(BindingDoctor, NamesAWordOfTheVocabularyAndAKeyTheTableLeftOut) {
  const TempFolder scratch;
  const auto form =
      Diagnoses(Load(TutorialWith(scratch, {{"form = \"phong\"", "form = \"blinn\""}})));
  ASSERT_FALSE(form.empty());
  EXPECT_THAT(form[0].second, HasSubstr("it passes with [model.specular] form = \"phong\" ("));
  EXPECT_THAT(form[0].second, HasSubstr(", now \"blinn\")"));

  const TempFolder other;
  const auto sum = Diagnoses(Load(TutorialWith(other, {{"color_on = \"sum\"", ""}})));
  ASSERT_FALSE(sum.empty());
  EXPECT_THAT(sum[0].second, HasSubstr("it passes with [model] color_on = \"sum\" ("));
  EXPECT_THAT(sum[0].second, HasSubstr(", not written)"));
}

TEST(BindingDoctor, SaysSoWhenNoOneKeyMakesTheCasePass) {
  const TempFolder scratch;
  const auto said = Diagnoses(Load(TutorialWith(
      scratch, {{"shininess = 32", "shininess = 16"}, {"strength = 0.1 ", "strength = 0.2 "}})));
  ASSERT_FALSE(said.empty());
  for (std::size_t i = 0; i < said.size(); ++i) {
    EXPECT_THAT(said[i].second, Not(HasSubstr("it passes with")));
    EXPECT_THAT(said[i].second,
                HasSubstr(i < BindingDoctor::kMaxSearches
                              ? "makes it pass; compare each [model] part with the shader"
                              : "no change of one key made its first 2 failing cases pass"))
        << said[i].first;
  }
}

TEST(BindingDoctor, SaysNothingOfShadersThatAreNotTheBindingsOwn) {
  const TempFolder scratch;
  // The example's wrong fragment stage, given as --shaders before the suite's own folder: a
  // shader under test, not the suite's own.
  const fs::path folder = TutorialWith(scratch, {});
  const Suite suite = Load(folder, {(kExample / "wrong").string(), (folder / "shaders").string()});
  const auto said = Diagnoses(suite);
  ASSERT_FALSE(said.empty()) << "the wrong shader fails";
  for (const auto& [id, text] : said) EXPECT_EQ(text, "") << id;
}

}  // namespace
}  // namespace shadecheck
