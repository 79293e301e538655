#include "harness/cases/binding.h"

#include <sys/stat.h>

#include <fstream>
#include <iterator>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "harness/scene/quantities.h"
#include "harness/cases/lecture_formulas.h"
#include "reference/model.h"
#include "tests/support/lecture_models.h"
#include "tests/support/temp_folder.h"

namespace shadecheck {
namespace {

using ::testing::Contains;
using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::Key;
using ::testing::Pair;
using ::testing::UnorderedElementsAre;
using reference::Correction;

constexpr Correction kRenormalize = Correction::kRenormalizeNormal;
constexpr Correction kFragmentOnly = Correction::kNormalizeFragmentOnly;

const std::filesystem::path kShadersDir = std::filesystem::path(SHADECHECK_SOURCE_DIR) / "shaders";

// LectureCompositionNames() as the message lists them, so that new models keep the test passing.
std::string KnownModels() {
  std::string known;
  for (std::string_view name : LectureCompositionNames()) {
    known += (known.empty() ? "" : ", ") + std::string(name);
  }
  return known;
}

// A folder with the stage files a binding names, so that only the binding text varies.
class BindingTest : public ::testing::Test {
 protected:
  BindingTest() {
    folder_.Write("s.vert", "");
    folder_.Write("s.frag", "");
  }

  std::filesystem::path Write(std::string_view text) { return folder_.Write("s.toml", text); }

  // The error of loading `text`, with the binding file's path left out.
  std::string ErrorOf(std::string_view text) {
    const std::filesystem::path file = Write(text);
    auto binding = LoadBinding(file);
    if (binding) return "loaded";
    const std::string prefix = file.string();
    const std::string& message = binding.error().message;
    return message.starts_with(prefix) ? message.substr(prefix.size()) : message;
  }

  TempFolder folder_;
};

constexpr std::string_view kValid = R"(vertex = "s.vert"
fragment = "s.frag"
model = "directional"

[attributes]
VertexPosition = "position"

[uniforms]
MVPMatrix = "mvp"
)";

TEST(LoadBinding, ReadsTheRealAmbientBinding) {
  const std::filesystem::path file = kShadersDir / "ambient.toml";
  auto binding = LoadBinding(file);
  ASSERT_TRUE(binding) << binding.error().message;
  EXPECT_EQ(binding->name, "ambient");
  EXPECT_EQ(binding->path, file.string());
  EXPECT_EQ(binding->vertex_file, "ambient.vert");
  EXPECT_EQ(binding->fragment_file, "ambient.frag");
  ASSERT_TRUE(binding->model);
  EXPECT_EQ(binding->model->name, "ambient");
  EXPECT_THAT(binding->attributes,
              UnorderedElementsAre(Pair("VertexPosition", Attribute::kPosition),
                                   Pair("VertexColor", Attribute::kColor)));
  EXPECT_THAT(binding->uniforms,
              UnorderedElementsAre(Pair("MVPMatrix", "mvp"), Pair("Ambient", "ambient")));
}

TEST(LoadBinding, ReadsTheRealDirectionalBinding) {
  auto binding = LoadBinding(kShadersDir / "directional.toml");
  ASSERT_TRUE(binding) << binding.error().message;
  ASSERT_TRUE(binding->model);
  EXPECT_EQ(binding->model->name, "directional");
  EXPECT_EQ(binding->attributes.at("VertexNormal"), Attribute::kNormal);
  EXPECT_EQ(binding->uniforms.size(), 8u);
  EXPECT_EQ(binding->uniforms.at("NormalMatrix"), "normal_matrix");
  EXPECT_EQ(binding->uniforms.at("LightDirection"), "light.direction_eye");
  EXPECT_EQ(binding->uniforms.at("Shininess"), "material.shininess");
}

TEST(LoadBinding, RealDirectionalBindingCorrectsDefectsThreeAndFour) {
  auto binding = LoadBinding(kShadersDir / "directional.toml");
  ASSERT_TRUE(binding) << binding.error().message;
  EXPECT_THAT(binding->corrections,
              UnorderedElementsAre(Pair("renormalize_normal", ElementsAre(kRenormalize, kFragmentOnly)),
                                   Pair("gate_specular", ElementsAre(Correction::kGateSpecular))));
}

TEST_F(BindingTest, ReadsCorrectionsByOption) {
  auto binding =
      LoadBinding(Write(std::string(kValid) + "[corrections]\nrenormalize_normal = \"true\"\n"));
  ASSERT_TRUE(binding) << binding.error().message;
  EXPECT_THAT(binding->corrections,
              UnorderedElementsAre(Pair("renormalize_normal", ElementsAre(kRenormalize))));
}

TEST_F(BindingTest, ReadsAnArrayOfCorrectionsAsAlternativeFixes) {
  auto binding = LoadBinding(Write(
      std::string(kValid) + "[corrections]\nrenormalize_normal = [\"true\", \"fragment_only\"]\n"));
  ASSERT_TRUE(binding) << binding.error().message;
  EXPECT_THAT(
      binding->corrections,
      UnorderedElementsAre(Pair("renormalize_normal", ElementsAre(kRenormalize, kFragmentOnly))));
}

TEST_F(BindingTest, CorrectionGivingAValueTwiceIsAnErrorAtTheSecond) {
  EXPECT_EQ(
      ErrorOf(std::string(kValid) + "[corrections]\nrenormalize_normal = [\"true\", \"true\"]\n"),
      ":11:31: corrections.renormalize_normal gives \"true\" twice");
}

TEST_F(BindingTest, EmptyArrayOfCorrectionsIsAnError) {
  EXPECT_EQ(ErrorOf(std::string(kValid) + "[corrections]\nrenormalize_normal = []\n"),
            ":11:22: corrections.renormalize_normal must not be empty");
}

TEST_F(BindingTest, CorrectionThatIsNoStringIsAnErrorAtIt) {
  EXPECT_EQ(ErrorOf(std::string(kValid) + "[corrections]\nrenormalize_normal = true\n"),
            ":11:22: corrections.renormalize_normal must be the option's value in the corrected "
            "formula (a string, or an array of them), not a boolean");
}

TEST_F(BindingTest, CorrectionOtherThanItsFixesIsAnErrorAtIt) {
  EXPECT_EQ(ErrorOf(std::string(kValid) + "[corrections]\nrenormalize_normal = \"false\"\n"),
            ":11:22: corrections.renormalize_normal must be \"true\" or \"fragment_only\", not "
            "\"false\"");
}

TEST_F(BindingTest, CorrectionOfAPartTheModelLacksIsAnErrorAtItsKey) {
  EXPECT_EQ(ErrorOf(std::string(kValid) + "[corrections]\nfog_space = \"eye\"\n"),
            ":11:1: reference model 'directional' has no part fog_space corrects (a fog)");
}

TEST_F(BindingTest, UnknownCorrectionIsAnErrorNamingTheKnownOnes) {
  EXPECT_EQ(ErrorOf(std::string(kValid) +
                    "[corrections]\ngate_specular = \"true\"\nfix_all = \"true\"\n"),
            ":12:1: unknown key 'fix_all' in [corrections] (known: renormalize_normal, "
            "gate_specular, fog_space, normal_transform, light_vector_from)");
}

TEST_F(BindingTest, RecordsWhereEachUniformIsBound) {
  auto binding = LoadBinding(Write(kValid));
  ASSERT_TRUE(binding) << binding.error().message;
  const SourcePos& pos = binding->uniform_pos.at("MVPMatrix");
  EXPECT_EQ(pos.path, binding->path);
  EXPECT_EQ(pos.line, 9);
  EXPECT_EQ(pos.column, 1);
}

TEST_F(BindingTest, NamesTheBindingAfterTheFileStem) {
  auto binding = LoadBinding(Write(kValid));
  ASSERT_TRUE(binding) << binding.error().message;
  EXPECT_EQ(binding->name, "s");
}

TEST_F(BindingTest, KeepsTheInitializerMarker) {
  auto binding = LoadBinding(Write(std::string(kValid) + "Gain = \"initializer\"\n"));
  ASSERT_TRUE(binding) << binding.error().message;
  EXPECT_EQ(binding->uniforms.at("Gain"), kInitializer);
}

TEST_F(BindingTest, AllowsNoUniformsTable) {
  auto binding = LoadBinding(Write(R"(vertex = "s.vert"
fragment = "s.frag"
model = "ambient"
[attributes]
P = "position"
)"));
  ASSERT_TRUE(binding) << binding.error().message;
  EXPECT_TRUE(binding->uniforms.empty());
}

TEST_F(BindingTest, UnknownTopLevelKeyIsAnError) {
  EXPECT_EQ(ErrorOf(R"(vertex = "s.vert"
fragment = "s.frag"
geometry = "s.geom"
model = "ambient"
[attributes]
P = "position"
)"),
            ":3:1: unknown key 'geometry'");
}

TEST_F(BindingTest, UnknownAttributeMeaningIsAnError) {
  EXPECT_EQ(ErrorOf(R"(vertex = "s.vert"
fragment = "s.frag"
model = "ambient"
[attributes]
VertexPosition = "position"
VertexUv = "uv"
)"),
            ":6:12: attributes.VertexUv must be \"position\", \"normal\" or \"color\", not \"uv\"");
}

TEST_F(BindingTest, UnknownQuantityIsAnError) {
  EXPECT_EQ(ErrorOf(std::string(kValid) + "Ambient = \"ambience\"\n"),
            ":10:11: unknown quantity 'ambience' for uniform 'Ambient'");
}

TEST_F(BindingTest, AUniformIsBoundToAQuantityAnInitializerOrAValue) {
  EXPECT_EQ(ErrorOf(std::string(kValid) + "Ambient = true\n"),
            ":10:11: uniforms.Ambient must be a number or an array of numbers, not a boolean (a "
            "uniform is bound to a scene quantity's name, \"initializer\" or a value)");
  EXPECT_EQ(ErrorOf(std::string(kValid) + "Ambient = [0.2, 0.3]\nTint = [1, 2, 3, 4, 5]\n"),
            ":11:8: uniforms.Tint must have 2, 3, 4, 9 or 16 numbers (vec2, vec3, vec4, mat3 or "
            "mat4), got 5");
}

TEST_F(BindingTest, AUniformMayTakeAValueOfTheBindingsOwn) {
  auto binding = LoadBinding(Write(std::string(kValid) + "Ambient = 0.2\n"));
  ASSERT_TRUE(binding) << binding.error().message;
  EXPECT_EQ(binding->uniforms.at("Ambient"), kBindingValue);
  EXPECT_EQ(binding->values.at("Ambient"), Value::Float(0.2));
}

TEST_F(BindingTest, UnknownModelIsAnError) {
  EXPECT_EQ(ErrorOf(R"(vertex = "s.vert"
fragment = "s.frag"
model = "toon"
[attributes]
P = "position"
)"),
            ":3:9: unknown model 'toon' (known: " + KnownModels() +
                "; or a [model] table, docs/models.md)");
}

TEST_F(BindingTest, MissingStageKeyIsAnError) {
  EXPECT_EQ(ErrorOf(R"(fragment = "s.frag"
model = "ambient"
[attributes]
P = "position"
)"),
            ":1:1: missing key 'vertex'");
}

TEST_F(BindingTest, MissingStageFileIsAnError) {
  EXPECT_EQ(ErrorOf(R"(vertex = "s.vert"
fragment = "t.frag"
model = "ambient"
[attributes]
P = "position"
)"),
            ":2:12: fragment file 't.frag' does not exist next to the binding file");
}

// A binding of the ambient model naming `vertex` and `fragment` as its stage files.
std::string WithStages(std::string_view vertex, std::string_view fragment) {
  return "vertex = \"" + std::string(vertex) + "\"\nfragment = \"" + std::string(fragment) +
         "\"\nmodel = \"ambient\"\n[attributes]\nP = \"position\"\n";
}

TEST_F(BindingTest, AbsoluteStagePathIsAnErrorAtItsKey) {
  EXPECT_EQ(ErrorOf(WithStages("/etc/passwd", "s.frag")),
            ":1:10: vertex file '/etc/passwd' is an absolute path; it must be relative to the "
            "folder " +
                folder_.root().string());
}

TEST_F(BindingTest, StagePathLeadingUpOutOfTheFolderIsAnErrorAtItsKey) {
  EXPECT_EQ(ErrorOf(WithStages("s.vert", "../../../etc/passwd")),
            ":2:12: fragment file '../../../etc/passwd' leads outside the folder " +
                folder_.root().string());
}

TEST_F(BindingTest, StageThroughALinkedFolderOutOfTheFolderIsAnErrorAtItsKey) {
  // A folder beside the test's own (a second TempFolder would share its name).
  const std::filesystem::path elsewhere = folder_.root().string() + "-elsewhere";
  std::filesystem::create_directories(elsewhere);
  std::ofstream(elsewhere / "x.frag") << "";
  std::filesystem::create_directory_symlink(elsewhere, folder_.root() / "out");
  const std::string error = ErrorOf(WithStages("s.vert", "out/x.frag"));
  const std::string target = std::filesystem::canonical(elsewhere / "x.frag").string();
  std::filesystem::remove_all(elsewhere);
  EXPECT_EQ(error, ":2:12: fragment file 'out/x.frag' leads outside the folder " +
                       folder_.root().string() + " (to " + target + ")");
}

TEST_F(BindingTest, FifoStageIsNamedAsAFifo) {
  ASSERT_EQ(::mkfifo((folder_.root() / "p.frag").c_str(), 0644), 0);
  EXPECT_EQ(ErrorOf(WithStages("s.vert", "p.frag")),
            ":2:12: fragment file " + (folder_.root() / "p.frag").string() +
                ": the shader file is a FIFO (named pipe), not a regular file");
}

TEST_F(BindingTest, MissingAttributesTableIsAnError) {
  EXPECT_EQ(ErrorOf(R"(vertex = "s.vert"
fragment = "s.frag"
model = "ambient"
)"),
            ":1:1: missing table [attributes]");
}

TEST_F(BindingTest, NoPositionAttributeIsAnError) {
  EXPECT_EQ(ErrorOf(R"(vertex = "s.vert"
fragment = "s.frag"
model = "ambient"
[attributes]
VertexColor = "color"
)"),
            ":4:1: no shader input is bound to \"position\" in [attributes]");
}

TEST_F(BindingTest, TomlSyntaxErrorReportsTomlsPositionAndDescription) {
  EXPECT_EQ(ErrorOf("vertex = \"s.vert\nfragment = \"s.frag\"\n"),
            ":1:17: Error while parsing string: unescaped control characters other than TAB "
            "(U+0009) are explicitly prohibited");
}

TEST_F(BindingTest, UnreadableFileIsAnError) {
  const std::filesystem::path file = folder_.root() / "missing.toml";
  auto binding = LoadBinding(file);
  ASSERT_FALSE(binding);
  EXPECT_EQ(binding.error().message,
            file.string() + ": cannot read the TOML file: No such file or directory");
}

TEST(LoadBindings, FindsTheRealShaders) {
  auto bindings = LoadBindings(kShadersDir);
  ASSERT_TRUE(bindings) << bindings.error().message;
  EXPECT_THAT(*bindings, Contains(Key("ambient")));
  EXPECT_THAT(*bindings, Contains(Key("directional")));
  EXPECT_EQ(bindings->at("directional").name, "directional");
}

TEST_F(BindingTest, LoadBindingsSkipsFilesThatAreNotToml) {
  Write(kValid);
  auto bindings = LoadBindings(folder_.root());
  ASSERT_TRUE(bindings) << bindings.error().message;
  EXPECT_THAT(*bindings, UnorderedElementsAre(Key("s")));
}

TEST_F(BindingTest, LoadBindingsFailsOnABadFile) {
  Write(kValid);
  const std::filesystem::path bad = folder_.Write("t.toml", "model = 1\n");
  auto bindings = LoadBindings(folder_.root());
  ASSERT_FALSE(bindings);
  EXPECT_EQ(bindings.error().message, bad.string() + ":1:1: missing key 'vertex'");
}

TEST(LoadBindings, MissingFolderIsAnError) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "shadecheck-no-such";
  auto bindings = LoadBindings(dir);
  ASSERT_FALSE(bindings);
  EXPECT_EQ(bindings.error().message, dir.string() + ": no such folder");
}

TEST(Docs, ListEveryQuantityABindingMayName) {
  std::ifstream in(std::filesystem::path(SHADECHECK_SOURCE_DIR) / "docs" / "cases.md");
  const std::string docs((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (const QuantityInfo& q : QuantityCatalogue()) {
    EXPECT_THAT(docs, HasSubstr("| `" + std::string(q.name) + "` | " +
                                std::string(TypeName(q.type)) + " | "))
        << "docs/cases.md does not list the quantity " << q.name;
  }
}

}  // namespace
}  // namespace shadecheck
