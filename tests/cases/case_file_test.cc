#include "harness/cases/case_file.h"

#include <cmath>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/cases/temp_folder.h"

namespace shadecheck {
namespace {

using ::testing::ElementsAre;
using ::testing::IsEmpty;
using ::testing::Pair;

using Bindings = std::map<std::string, ShaderBinding, std::less<>>;

// The two lecture shaders' bindings, as shaders/*.toml writes them.
Bindings TestBindings() {
  ShaderBinding ambient;
  ambient.name = "ambient";
  ambient.model = "ambient";
  ambient.uniforms = {{"MVPMatrix", "mvp"}, {"Ambient", "ambient"}};
  ShaderBinding directional;
  directional.name = "directional";
  directional.model = "directional";
  directional.uniforms = {{"MVPMatrix", "mvp"},
                          {"NormalMatrix", "normal_matrix"},
                          {"LightDirection", "light.direction_eye"},
                          {"HalfVector", "light.half_vector_eye"},
                          {"Ambient", "ambient.rgb"},
                          {"LightColor", "light.color"},
                          {"Shininess", "material.shininess"},
                          {"Strength", "material.strength"}};
  Bindings bindings;
  bindings.emplace("ambient", ambient);
  bindings.emplace("directional", directional);
  return bindings;
}

class CaseFileTest : public ::testing::Test {
 protected:
  // Writes `text` to `relative` under the cases folder and loads that one file.
  Result<std::vector<CaseSpec>> Load(std::string_view relative, std::string_view text) {
    return LoadCaseFile(folder_.Write(relative, text), folder_.root(), bindings_);
  }

  // The one case `text` describes; fails the test if it does not load.
  CaseSpec LoadOne(std::string_view text) {
    auto cases = Load("x.toml", text);
    if (!cases) {
      ADD_FAILURE() << cases.error().message;
      return {};
    }
    EXPECT_EQ(cases->size(), 1u);
    return cases->empty() ? CaseSpec{} : cases->front();
  }

  // The error of loading `text` as x.toml, with the file's path left out.
  std::string ErrorOf(std::string_view text) {
    auto cases = Load("x.toml", text);
    if (cases) return "loaded";
    const std::string prefix = (folder_.root() / "x.toml").string();
    const std::string& message = cases.error().message;
    return message.starts_with(prefix) ? message.substr(prefix.size()) : message;
  }

  // The ids LoadCases gives for the folder.
  std::vector<std::string> Ids() {
    auto cases = LoadCases(folder_.root(), bindings_);
    if (!cases) {
      ADD_FAILURE() << cases.error().message;
      return {};
    }
    std::vector<std::string> ids;
    for (const CaseSpec& c : *cases) ids.push_back(c.id);
    return ids;
  }

  TempFolder folder_;
  Bindings bindings_ = TestBindings();
};

// --- Defaults and sections ------------------------------------------------------------------

TEST_F(CaseFileTest, MinimalFileGivesTheDefaultScene) {
  const CaseSpec c = LoadOne("shader = \"directional\"\n");
  EXPECT_EQ(c.id, "directional/x");
  EXPECT_EQ(c.shader, "directional");
  EXPECT_EQ(c.path, (folder_.root() / "x.toml").string());
  EXPECT_EQ(c.description, "");
  EXPECT_THAT(c.params, IsEmpty());
  EXPECT_THAT(c.overrides, IsEmpty());
  const Scene defaults;
  EXPECT_EQ(c.scene.width, 64);
  EXPECT_EQ(c.scene.height, 64);
  EXPECT_EQ(c.scene.clear_color, defaults.clear_color);
  EXPECT_EQ(c.scene.camera.projection, Projection::kOrthographic);
  EXPECT_EQ(c.scene.camera.eye, defaults.camera.eye);
  EXPECT_EQ(c.scene.camera.half_height, defaults.camera.half_height);
  EXPECT_EQ(c.scene.ambient, defaults.ambient);
  EXPECT_EQ(c.scene.material.shininess, defaults.material.shininess);
  ASSERT_EQ(c.scene.objects.size(), 1u);
  EXPECT_EQ(c.scene.objects[0].model.scale, glm::dvec3(1.0));
  EXPECT_EQ(c.scene.objects[0].quad.size, glm::dvec2(2.0, 2.0));
  EXPECT_EQ(c.scene.objects[0].quad.normal_field, NormalField::kFlat);
}

TEST_F(CaseFileTest, MinimalFileHasOneLightFacingTheQuad) {
  const CaseSpec c = LoadOne("shader = \"directional\"\n");
  ASSERT_EQ(c.scene.lights.size(), 1u);
  EXPECT_EQ(c.scene.lights[0].kind, LightKind::kDirectional);
  EXPECT_EQ(c.scene.lights[0].direction, glm::dvec3(0.0, 0.0, 1.0));
  EXPECT_EQ(c.scene.lights[0].color, glm::dvec3(1.0));
}

TEST_F(CaseFileTest, RecordsWhereTheShaderKeyIs) {
  const CaseSpec c = LoadOne("# comment\n  shader = \"directional\"\n");
  EXPECT_EQ(c.where.path, c.path);
  EXPECT_EQ(c.where.line, 2);
  EXPECT_EQ(c.where.column, 3);
}

TEST_F(CaseFileTest, KeepsTheDescription) {
  const CaseSpec c = LoadOne("shader = \"directional\"\ndescription = \"lit from behind\"\n");
  EXPECT_EQ(c.description, "lit from behind");
}

TEST_F(CaseFileTest, ImageSetsSizeAndClearColor) {
  const CaseSpec c = LoadOne(R"(shader = "directional"
[image]
width = 32
height = 16
clear_color = [0.1, 0.2, 0.3, 0.5]
)");
  EXPECT_EQ(c.scene.width, 32);
  EXPECT_EQ(c.scene.height, 16);
  EXPECT_EQ(c.scene.clear_color, glm::dvec4(0.1, 0.2, 0.3, 0.5));
}

TEST_F(CaseFileTest, CameraSetsAPerspectiveCamera) {
  const CaseSpec c = LoadOne(R"(shader = "directional"
[camera]
projection = "perspective"
eye = [1, 2, 5]
target = [0, 0, -1]
up = [0, 0, 1]
fov_y = 60
near = 0.5
far = 20
)");
  const Camera& cam = c.scene.camera;
  EXPECT_EQ(cam.projection, Projection::kPerspective);
  EXPECT_EQ(cam.eye, glm::dvec3(1.0, 2.0, 5.0));
  EXPECT_EQ(cam.target, glm::dvec3(0.0, 0.0, -1.0));
  EXPECT_EQ(cam.up, glm::dvec3(0.0, 0.0, 1.0));
  EXPECT_EQ(cam.fov_y_degrees, 60.0);
  EXPECT_EQ(cam.near, 0.5);
  EXPECT_EQ(cam.far, 20.0);
}

TEST_F(CaseFileTest, CameraSetsTheOrthographicHalfHeight) {
  const CaseSpec c = LoadOne("shader = \"directional\"\n[camera]\nhalf_height = 2.5\n");
  EXPECT_EQ(c.scene.camera.half_height, 2.5);
}

TEST_F(CaseFileTest, ModelSetsTheTransform) {
  const CaseSpec c = LoadOne(R"(shader = "directional"
[model]
translate = [0.5, 0, -1]
rotate = [30, 0, 90]
scale = [2, 0.5, -1]
)");
  const Transform& t = c.scene.objects.at(0).model;
  EXPECT_EQ(t.translate, glm::dvec3(0.5, 0.0, -1.0));
  EXPECT_EQ(t.rotate_degrees, glm::dvec3(30.0, 0.0, 90.0));
  EXPECT_EQ(t.scale, glm::dvec3(2.0, 0.5, -1.0));
}

TEST_F(CaseFileTest, QuadSetsGeometryAndColors) {
  const CaseSpec c = LoadOne(R"(shader = "directional"
[quad]
size = [3, 1.5]
tessellation = [8, 4]
normals = "cap"
amplitude = 0.5
color = "checker"
color_a = [1, 0, 0, 1]
color_b = [0, 0, 1, 0.25]
)");
  const Quad& q = c.scene.objects.at(0).quad;
  EXPECT_EQ(q.size, glm::dvec2(3.0, 1.5));
  EXPECT_EQ(q.tessellation_x, 8);
  EXPECT_EQ(q.tessellation_y, 4);
  EXPECT_EQ(q.normal_field, NormalField::kCap);
  EXPECT_EQ(q.amplitude, 0.5);
  EXPECT_EQ(q.color_field, ColorField::kChecker);
  EXPECT_EQ(q.color_a, glm::dvec4(1.0, 0.0, 0.0, 1.0));
  EXPECT_EQ(q.color_b, glm::dvec4(0.0, 0.0, 1.0, 0.25));
}

TEST_F(CaseFileTest, LightDirectionIsNormalised) {
  const CaseSpec c = LoadOne(R"(shader = "directional"
[[light]]
direction = [0, 3, 4]
color = [0.5, 1, 2]
)");
  ASSERT_EQ(c.scene.lights.size(), 1u);
  const glm::dvec3 d = c.scene.lights[0].direction;
  EXPECT_EQ(d.x, 0.0);
  EXPECT_DOUBLE_EQ(d.y, 0.6);
  EXPECT_DOUBLE_EQ(d.z, 0.8);
  EXPECT_EQ(c.scene.lights[0].color, glm::dvec3(0.5, 1.0, 2.0));
}

TEST_F(CaseFileTest, LightElevationNinetyPointsAlongPlusZ) {
  const CaseSpec c = LoadOne("shader = \"directional\"\n[[light]]\nelevation = 90\n");
  EXPECT_EQ(c.scene.lights.at(0).direction, glm::dvec3(0.0, 0.0, 1.0));
}

TEST_F(CaseFileTest, LightAzimuthTurnsFromPlusXTowardsPlusY) {
  const CaseSpec c = LoadOne("shader = \"directional\"\n[[light]]\nelevation = 0\nazimuth = 90\n");
  EXPECT_EQ(c.scene.lights.at(0).direction, glm::dvec3(0.0, 1.0, 0.0));
}

TEST(DirectionFromAngles, TiltsTowardsTheAzimuth) {
  const glm::dvec3 d = DirectionFromAngles(30.0, 180.0);
  EXPECT_DOUBLE_EQ(d.x, -std::sqrt(3.0) / 2.0);
  EXPECT_EQ(d.y, 0.0);
  EXPECT_DOUBLE_EQ(d.z, 0.5);
}

TEST(DirectionFromAngles, NegativeElevationIsBehindTheQuad) {
  EXPECT_EQ(DirectionFromAngles(-90.0, 0.0), glm::dvec3(0.0, 0.0, -1.0));
}

TEST_F(CaseFileTest, KeepsSeveralLightsInOrder) {
  const CaseSpec c = LoadOne(R"(shader = "directional"
[[light]]
direction = [0, 0, 1]
[[light]]
kind = "point"
position = [1, 2, 3]
)");
  ASSERT_EQ(c.scene.lights.size(), 2u);
  EXPECT_EQ(c.scene.lights[0].kind, LightKind::kDirectional);
  EXPECT_EQ(c.scene.lights[1].kind, LightKind::kPoint);
  EXPECT_EQ(c.scene.lights[1].position, glm::dvec3(1.0, 2.0, 3.0));
}

TEST_F(CaseFileTest, EmptyLightListLeavesNoLightsForTheAmbientShader) {
  const CaseSpec c = LoadOne("shader = \"ambient\"\nlight = []\n");
  EXPECT_THAT(c.scene.lights, IsEmpty());
}

TEST_F(CaseFileTest, AmbientAndMaterialAreRead) {
  const CaseSpec c = LoadOne(R"(shader = "directional"
ambient = [0.1, 0.2, 0.3, 1]
[material]
shininess = 8
strength = 0.5
)");
  EXPECT_EQ(c.scene.ambient, glm::dvec4(0.1, 0.2, 0.3, 1.0));
  EXPECT_EQ(c.scene.material.shininess, 8.0);
  EXPECT_EQ(c.scene.material.strength, 0.5);
}

TEST_F(CaseFileTest, UniformOverridesTakeTheirTypeFromTheToml) {
  const CaseSpec c = LoadOne(R"(shader = "directional"
[uniforms]
Shininess = 16
Strength = 0.5
LightColor = [1, 0.5, 0]
Ambient = [0.1, 0.1, 0.1, 1]
)");
  ASSERT_EQ(c.overrides.size(), 4u);
  EXPECT_EQ(c.overrides.at("Shininess").value.type, ValueType::kInt);
  EXPECT_EQ(c.overrides.at("Shininess").value.v[0], 16.0);
  EXPECT_EQ(c.overrides.at("Strength").value.type, ValueType::kFloat);
  EXPECT_EQ(c.overrides.at("Strength").value.v[0], 0.5);
  EXPECT_EQ(c.overrides.at("LightColor").value.type, ValueType::kVec3);
  EXPECT_EQ(c.overrides.at("LightColor").value.AsVec3(), glm::dvec3(1.0, 0.5, 0.0));
  EXPECT_EQ(c.overrides.at("Ambient").value.type, ValueType::kVec4);
  EXPECT_EQ(c.overrides.at("LightColor").where.line, 5);
  EXPECT_EQ(c.overrides.at("LightColor").where.column, 14);
}

TEST_F(CaseFileTest, NineNumbersAreAColumnMajorMat3) {
  const CaseSpec c = LoadOne(R"(shader = "directional"
[uniforms]
NormalMatrix = [1, 2, 3, 4, 5, 6, 7, 8, 9]
)");
  const Value& m = c.overrides.at("NormalMatrix").value;
  EXPECT_EQ(m.type, ValueType::kMat3);
  EXPECT_EQ(m.AsMat3()[1], glm::dvec3(4.0, 5.0, 6.0));  // second column
}

TEST_F(CaseFileTest, FourColumnsOfFourAreAMat4) {
  const CaseSpec c = LoadOne(R"(shader = "directional"
[uniforms]
MVPMatrix = [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0.5, 0, 0, 1]]
)");
  const Value& m = c.overrides.at("MVPMatrix").value;
  EXPECT_EQ(m.type, ValueType::kMat4);
  EXPECT_EQ(m.AsMat4()[3], glm::dvec4(0.5, 0.0, 0.0, 1.0));  // translation column
}

// --- Sweeps ---------------------------------------------------------------------------------

TEST_F(CaseFileTest, SweepListGivesOneCasePerValueInOrder) {
  auto cases = Load("x.toml", R"(shader = "directional"
[sweep]
"material.shininess" = [1, 8, 64, 512]
)");
  ASSERT_TRUE(cases) << cases.error().message;
  ASSERT_EQ(cases->size(), 4u);
  EXPECT_EQ((*cases)[0].id, "directional/x[material.shininess=1]");
  EXPECT_EQ((*cases)[3].id, "directional/x[material.shininess=512]");
  EXPECT_THAT((*cases)[1].params, ElementsAre(Pair("material.shininess", "8")));
  EXPECT_EQ((*cases)[2].scene.material.shininess, 64.0);
}

TEST_F(CaseFileTest, SweepRangeIsAnInclusiveLinspace) {
  auto cases = Load("x.toml", R"(shader = "directional"
[sweep]
"light.elevation" = { from = -80, to = 80, steps = 10 }
)");
  ASSERT_TRUE(cases) << cases.error().message;
  ASSERT_EQ(cases->size(), 10u);
  EXPECT_EQ((*cases)[0].id, "directional/x[light.elevation=-80]");
  EXPECT_EQ((*cases)[1].id, "directional/x[light.elevation=-62.2222]");
  EXPECT_EQ((*cases)[9].id, "directional/x[light.elevation=80]");
  EXPECT_EQ((*cases)[9].scene.lights.at(0).direction, DirectionFromAngles(80.0, 0.0));
}

TEST_F(CaseFileTest, SweepAcceptsAnUnquotedDottedKey) {
  auto cases =
      Load("x.toml", "shader = \"directional\"\n[sweep]\nquad.normals = [\"flat\", \"cap\"]\n");
  ASSERT_TRUE(cases) << cases.error().message;
  ASSERT_EQ(cases->size(), 2u);
  EXPECT_EQ((*cases)[1].id, "directional/x[quad.normals=cap]");
  EXPECT_EQ((*cases)[1].scene.objects.at(0).quad.normal_field, NormalField::kCap);
}

TEST_F(CaseFileTest, SweepProductVariesTheFirstWrittenKeySlowest) {
  auto cases = Load("x.toml", R"(shader = "directional"
[sweep]
"quad.amplitude" = [0.5, 0.25]
"material.shininess" = [8, 64]
)");
  ASSERT_TRUE(cases) << cases.error().message;
  std::vector<std::string> ids;
  for (const CaseSpec& c : *cases) ids.push_back(c.id);
  EXPECT_THAT(ids, ElementsAre("directional/x[quad.amplitude=0.5,material.shininess=8]",
                               "directional/x[quad.amplitude=0.5,material.shininess=64]",
                               "directional/x[quad.amplitude=0.25,material.shininess=8]",
                               "directional/x[quad.amplitude=0.25,material.shininess=64]"));
}

TEST_F(CaseFileTest, SweepPrintsEnoughDigitsToTellValuesApart) {
  auto cases = Load("x.toml", R"(shader = "directional"
[sweep]
"material.strength" = [0.1000001, 0.1000002]
)");
  ASSERT_TRUE(cases) << cases.error().message;
  ASSERT_EQ(cases->size(), 2u);
  EXPECT_EQ((*cases)[0].id, "directional/x[material.strength=0.1000001]");
  EXPECT_EQ((*cases)[1].id, "directional/x[material.strength=0.1000002]");
}

TEST_F(CaseFileTest, SweepOverridesAUniform) {
  auto cases = Load("x.toml", R"(shader = "directional"
[sweep]
"uniforms.LightColor" = [[1, 0, 0], [0, 1, 0]]
)");
  ASSERT_TRUE(cases) << cases.error().message;
  ASSERT_EQ(cases->size(), 2u);
  EXPECT_EQ((*cases)[1].id, "directional/x[uniforms.LightColor=[0,1,0]]");
  EXPECT_EQ((*cases)[1].overrides.at("LightColor").value.AsVec3(), glm::dvec3(0.0, 1.0, 0.0));
}

TEST_F(CaseFileTest, SweepOfTheLightChangesOnlyTheFirstLight) {
  auto cases = Load("x.toml", R"(shader = "directional"
[[light]]
elevation = 10
[[light]]
elevation = 20
[sweep]
"light.elevation" = [90]
)");
  ASSERT_TRUE(cases) << cases.error().message;
  EXPECT_EQ(cases->at(0).scene.lights.at(0).direction, glm::dvec3(0.0, 0.0, 1.0));
  EXPECT_EQ(cases->at(0).scene.lights.at(1).direction, DirectionFromAngles(20.0, 0.0));
}

// --- Ids ------------------------------------------------------------------------------------

TEST_F(CaseFileTest, IdDropsAFolderNamedLikeTheShader) {
  auto cases = Load("directional/backlit.toml", "shader = \"directional\"\n");
  ASSERT_TRUE(cases) << cases.error().message;
  EXPECT_EQ(cases->at(0).id, "directional/backlit");
}

TEST_F(CaseFileTest, IdKeepsAFolderNamedOtherwise) {
  auto cases = Load("defects/x.toml", "shader = \"directional\"\n");
  ASSERT_TRUE(cases) << cases.error().message;
  EXPECT_EQ(cases->at(0).id, "directional/defects/x");
}

TEST_F(CaseFileTest, IdKeepsAShaderFolderBelowTheTop) {
  auto cases = Load("defects/directional/x.toml", "shader = \"directional\"\n");
  ASSERT_TRUE(cases) << cases.error().message;
  EXPECT_EQ(cases->at(0).id, "directional/defects/directional/x");
}

TEST_F(CaseFileTest, FileNameWithASpaceIsAnError) {
  auto cases = Load("a b.toml", "shader = \"directional\"\n");
  ASSERT_FALSE(cases);
  EXPECT_EQ(cases.error().message,
            (folder_.root() / "a b.toml").string() +
                ":1:1: case name 'a b' must not contain spaces, '[', ']', ',' or '='");
}

TEST_F(CaseFileTest, LoadCasesSortsFilesByIdAndKeepsSweepOrder) {
  folder_.Write("directional/zeta.toml", "shader = \"directional\"\n");
  folder_.Write("b.toml", "shader = \"ambient\"\n");
  folder_.Write("directional/alpha.toml",
                "shader = \"directional\"\n[sweep]\n\"material.shininess\" = [64, 8]\n");
  folder_.Write("notes.txt", "not a case");
  EXPECT_THAT(Ids(), ElementsAre("ambient/b", "directional/alpha[material.shininess=64]",
                                 "directional/alpha[material.shininess=8]", "directional/zeta"));
}

TEST_F(CaseFileTest, LoadCasesRejectsADuplicateIdNamingBothFiles) {
  const std::filesystem::path first =
      folder_.Write("directional/x.toml", "shader = \"directional\"\n");
  const std::filesystem::path second = folder_.Write("x.toml", "\nshader = \"directional\"\n");
  auto cases = LoadCases(folder_.root(), bindings_);
  ASSERT_FALSE(cases);
  EXPECT_EQ(cases.error().message,
            second.string() + ":2:1: case id 'directional/x' is also the id of " + first.string());
}

TEST_F(CaseFileTest, LoadCasesFailsOnTheFirstBadFileInPathOrder) {
  const std::filesystem::path a = folder_.Write("a.toml", "shader = \"phong\"\n");
  folder_.Write("b.toml", "shader = 1\n");
  auto cases = LoadCases(folder_.root(), bindings_);
  ASSERT_FALSE(cases);
  EXPECT_EQ(cases.error().message,
            a.string() + ":1:10: unknown shader 'phong' (known: ambient, directional)");
}

TEST_F(CaseFileTest, LoadCasesOnAMissingFolderIsAnError) {
  const std::filesystem::path dir = folder_.root() / "nothing";
  auto cases = LoadCases(dir, bindings_);
  ASSERT_FALSE(cases);
  EXPECT_EQ(cases.error().message, dir.string() + ": no such folder");
}

TEST_F(CaseFileTest, LoadsAgainstTheRealBindingFiles) {
  auto bindings = LoadBindings(std::filesystem::path(SHADECHECK_SOURCE_DIR) / "shaders");
  ASSERT_TRUE(bindings) << bindings.error().message;
  folder_.Write("directional/backlit.toml", R"(shader = "directional"
[[light]]
elevation = -30
[uniforms]
Shininess = 4.0
)");
  auto cases = LoadCases(folder_.root(), *bindings);
  ASSERT_TRUE(cases) << cases.error().message;
  ASSERT_EQ(cases->size(), 1u);
  EXPECT_EQ(cases->at(0).id, "directional/backlit");
}

// The ```toml block after `heading` in docs/cases.md.
std::string DocsExample(std::string_view heading) {
  std::ifstream in(std::filesystem::path(SHADECHECK_SOURCE_DIR) / "docs" / "cases.md");
  const std::string docs((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t at = docs.find(heading);
  if (at == std::string::npos) return "";
  const std::size_t begin = docs.find("```toml\n", at);
  if (begin == std::string::npos) return "";
  const std::size_t end = docs.find("```", begin + 8);
  return docs.substr(begin + 8, end - begin - 8);
}

TEST_F(CaseFileTest, TheDocsCompleteExampleLoads) {
  auto bindings = LoadBindings(std::filesystem::path(SHADECHECK_SOURCE_DIR) / "shaders");
  ASSERT_TRUE(bindings) << bindings.error().message;
  const std::string example = DocsExample("### A complete example");
  ASSERT_FALSE(example.empty());
  folder_.Write("directional/tilted_cap.toml", example);
  auto cases = LoadCases(folder_.root(), *bindings);
  ASSERT_TRUE(cases) << cases.error().message;
  ASSERT_EQ(cases->size(), 8u);
  EXPECT_EQ(cases->front().id, "directional/tilted_cap[material.shininess=8,light.azimuth=0]");
  EXPECT_EQ(cases->back().id, "directional/tilted_cap[material.shininess=64,light.azimuth=90]");
}

// --- Errors ---------------------------------------------------------------------------------

TEST_F(CaseFileTest, UnknownKeyInASectionIsAnError) {
  EXPECT_EQ(ErrorOf(R"(shader = "directional"

[quad]
colour = "checker"
)"),
            ":4:1: unknown key 'colour' in [quad]");
}

TEST_F(CaseFileTest, UnknownTopLevelKeyIsAnError) {
  EXPECT_EQ(ErrorOf("shader = \"directional\"\nbackground = [0, 0, 0, 1]\n"),
            ":2:1: unknown key 'background'");
}

TEST_F(CaseFileTest, UnknownSectionIsAnError) {
  EXPECT_EQ(ErrorOf("shader = \"directional\"\n[lights]\n"), ":2:2: unknown key 'lights'");
}

TEST_F(CaseFileTest, UnknownKeyInALightIsAnError) {
  EXPECT_EQ(ErrorOf("shader = \"directional\"\n[[light]]\ndir = [0, 0, 1]\n"),
            ":3:1: unknown key 'dir' in [[light]]");
}

TEST_F(CaseFileTest, SingleLightTableIsAnError) {
  EXPECT_EQ(ErrorOf("shader = \"directional\"\n[light]\nelevation = 45\n"),
            ":2:1: light must be an array of tables ([[light]]), not a table");
}

TEST_F(CaseFileTest, WrongTypeIsAnError) {
  EXPECT_EQ(ErrorOf("shader = \"directional\"\n[image]\nwidth = \"big\"\n"),
            ":3:9: image.width must be an integer, not a string");
}

TEST_F(CaseFileTest, WrongArrayLengthIsAnError) {
  EXPECT_EQ(ErrorOf("shader = \"directional\"\n[camera]\neye = [0, 3]\n"),
            ":3:7: camera.eye must be an array of 3 numbers, got 2");
}

TEST_F(CaseFileTest, WrongElementTypeIsAnErrorAtTheElement) {
  EXPECT_EQ(ErrorOf("shader = \"directional\"\n[quad]\ncolor_a = [1, 1, \"x\", 1]\n"),
            ":3:18: quad.color_a[2] must be a number, not a string");
}

TEST_F(CaseFileTest, OutOfRangeValueIsAnError) {
  EXPECT_EQ(ErrorOf("shader = \"directional\"\n[quad]\nnormals = \"cap\"\namplitude = 1.0\n"),
            ":4:13: quad.amplitude must be in [0, 1), got 1");
}

TEST_F(CaseFileTest, ImageSizeAboveTheLimitIsAnError) {
  EXPECT_EQ(ErrorOf("shader = \"directional\"\n[image]\nheight = 5000\n"),
            ":3:10: image.height must be in [1, 4096], got 5000");
}

TEST_F(CaseFileTest, UnknownChoiceIsAnError) {
  EXPECT_EQ(ErrorOf("shader = \"directional\"\n[quad]\ncolor = \"stripes\"\n"),
            ":3:9: quad.color must be \"constant\", \"gradient\" or \"checker\", not \"stripes\"");
}

TEST_F(CaseFileTest, FarNotBeyondNearIsAnError) {
  EXPECT_EQ(ErrorOf("shader = \"directional\"\n[camera]\nnear = 5\nfar = 2\n"),
            ":4:7: camera.far (2) must be greater than camera.near (5)");
}

TEST_F(CaseFileTest, UpAlongTheViewIsAnError) {
  EXPECT_EQ(ErrorOf("shader = \"directional\"\n[camera]\nup = [0, 0, -2]\n"),
            ":3:6: camera.up must not be zero or parallel to the view direction");
}

TEST_F(CaseFileTest, DirectionAndElevationTogetherAreAnError) {
  EXPECT_EQ(ErrorOf("shader = \"directional\"\n[[light]]\ndirection = [0, 0, 1]\nelevation = 45\n"),
            ":4:13: give light.direction or light.elevation and light.azimuth, not both");
}

TEST_F(CaseFileTest, AzimuthWithoutElevationIsAnError) {
  EXPECT_EQ(ErrorOf("shader = \"directional\"\n[[light]]\nazimuth = 45\n"),
            ":3:11: light.azimuth needs light.elevation");
}

TEST_F(CaseFileTest, NoLightForAShaderThatNeedsOneIsAnError) {
  EXPECT_EQ(ErrorOf("shader = \"directional\"\nlight = []\n"),
            ":2:9: shader 'directional' binds HalfVector to light.half_vector_eye, which needs a "
            "[[light]]");
}

TEST_F(CaseFileTest, UnknownShaderIsAnError) {
  EXPECT_EQ(ErrorOf("shader = \"gouraud\"\n"),
            ":1:10: unknown shader 'gouraud' (known: ambient, directional)");
}

TEST_F(CaseFileTest, MissingShaderIsAnError) {
  EXPECT_EQ(ErrorOf("[image]\nwidth = 8\n"), ":1:1: missing key 'shader'");
}

TEST_F(CaseFileTest, UnknownUniformIsAnError) {
  EXPECT_EQ(ErrorOf("shader = \"ambient\"\n[uniforms]\nShininess = 8\n"),
            ":3:1: unknown uniform 'Shininess' for shader 'ambient' (bound: Ambient, MVPMatrix)");
}

TEST_F(CaseFileTest, UniformOfNoGlslShapeIsAnError) {
  EXPECT_EQ(ErrorOf("shader = \"ambient\"\n[uniforms]\nAmbient = [1, 1, 1, 1, 1]\n"),
            ":3:11: uniforms.Ambient must have 2, 3, 4, 9 or 16 numbers (vec2, vec3, vec4, mat3 "
            "or mat4), got 5");
}

TEST_F(CaseFileTest, TomlSyntaxErrorIsReportedAtTomlsPosition) {
  EXPECT_EQ(ErrorOf("shader = \"directional\"\n[quad\n"),
            ":2:6: Error while parsing table header: expected ']', saw '\\n'");
}

TEST_F(CaseFileTest, UnknownSweepKeyIsAnError) {
  EXPECT_EQ(ErrorOf("shader = \"directional\"\n[sweep]\n\"material.shine\" = [1, 2]\n"),
            ":3:1: unknown sweep key 'material.shine'");
}

TEST_F(CaseFileTest, SweepOfAUniformTheShaderDoesNotBindIsAnError) {
  EXPECT_EQ(ErrorOf("shader = \"ambient\"\n[sweep]\n\"uniforms.Shininess\" = [1, 2]\n"),
            ":3:1: unknown sweep key 'uniforms.Shininess'");
}

TEST_F(CaseFileTest, SweepValueOutOfRangeIsAnErrorAtTheValue) {
  EXPECT_EQ(ErrorOf("shader = \"directional\"\n[sweep]\n\"light.elevation\" = [0, 100]\n"),
            ":3:25: light.elevation must be in [-90, 90], got 100");
}

TEST_F(CaseFileTest, SweepRepeatingAValueIsAnError) {
  EXPECT_EQ(ErrorOf("shader = \"directional\"\n[sweep]\n\"material.shininess\" = [8, 8.0]\n"),
            ":3:28: sweep 'material.shininess' repeats the value 8");
}

TEST_F(CaseFileTest, SweepRangeWithoutStepsIsAnError) {
  EXPECT_EQ(
      ErrorOf("shader = \"directional\"\n[sweep]\n\"light.azimuth\" = { from = 0, to = 90 }\n"),
      ":3:19: sweep 'light.azimuth' needs from, to and steps");
}

TEST_F(CaseFileTest, SweepRangeWithAnUnknownKeyIsAnError) {
  EXPECT_EQ(ErrorOf("shader = \"directional\"\n[sweep]\n\"light.azimuth\" = { from = 0, to = 9, "
                    "step = 2 }\n"),
            ":3:39: unknown key 'step' in sweep 'light.azimuth'");
}

TEST_F(CaseFileTest, SweepWithoutValuesIsAnError) {
  EXPECT_EQ(ErrorOf("shader = \"directional\"\n[sweep]\n\"material.strength\" = []\n"),
            ":3:23: sweep 'material.strength' lists no values");
}

}  // namespace
}  // namespace shadecheck
