#include "harness/cases/case_file.h"

#include <cmath>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "harness/cases/lecture_formulas.h"
#include "tests/support/temp_folder.h"

namespace shadecheck {
namespace {

using ::testing::ElementsAre;
using ::testing::IsEmpty;
using ::testing::Not;
using ::testing::Pair;

using Bindings = std::map<std::string, ShaderBinding, std::less<>>;

// The two lecture shaders' bindings, as shaders/*.toml writes them.
Bindings TestBindings() {
  ShaderBinding ambient;
  ambient.name = "ambient";
  ambient.model = LectureComposition("ambient");
  ambient.uniforms = {{"MVPMatrix", "mvp"}, {"Ambient", "ambient"}};
  ShaderBinding directional;
  directional.name = "directional";
  directional.model = LectureComposition("directional");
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

TEST_F(CaseFileTest, MinimalFileLightIsAnUnattenuatedWorldLightWithTheDefaultCone) {
  const Light l = LoadOne("shader = \"directional\"\n").scene.lights.at(0);
  EXPECT_EQ(l.space, LightSpace::kWorld);
  EXPECT_EQ(l.position, glm::dvec3(0.0, 0.0, 5.0));
  EXPECT_EQ(l.attenuation, glm::dvec3(1.0, 0.0, 0.0));
  EXPECT_EQ(l.cone_direction, glm::dvec3(0.0, 0.0, -1.0));
  EXPECT_EQ(l.cutoff_degrees, 30.0);
  EXPECT_EQ(l.exponent, 1.0);
}

TEST_F(CaseFileTest, MinimalFileHasNoDepthTestAndTheLastProvokingVertex) {
  const CaseSpec c = LoadOne("shader = \"directional\"\n");
  EXPECT_FALSE(c.scene.depth_test);
  EXPECT_EQ(c.scene.clear_depth, 1.0);
  EXPECT_EQ(c.scene.provoking_vertex, ProvokingVertex::kLast);
}

TEST_F(CaseFileTest, MinimalFileHasNoCorrectionsAndExpectsAPass) {
  const CaseSpec c = LoadOne("shader = \"directional\"\n");
  EXPECT_TRUE(c.corrections.empty());
  EXPECT_FALSE(c.reference_provoking_vertex);
  EXPECT_FALSE(c.expect_xfail);
  EXPECT_EQ(c.expect_reason, "");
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

// --- Objects --------------------------------------------------------------------------------

TEST_F(CaseFileTest, ObjectsAreKeptInTheOrderWritten) {
  const CaseSpec c = LoadOne(R"(shader = "directional"
[[object]]
model = { translate = [0, 0, -1] }
[[object]]
model = { translate = [0.5, 0, 0] }
[[object]]
model = { translate = [-0.5, 0, 0] }
)");
  ASSERT_EQ(c.scene.objects.size(), 3u);
  EXPECT_EQ(c.scene.objects[0].model.translate, glm::dvec3(0.0, 0.0, -1.0));
  EXPECT_EQ(c.scene.objects[1].model.translate, glm::dvec3(0.5, 0.0, 0.0));
  EXPECT_EQ(c.scene.objects[2].model.translate, glm::dvec3(-0.5, 0.0, 0.0));
}

TEST_F(CaseFileTest, EmptyObjectIsTheDefaultQuadAtTheOrigin) {
  const CaseSpec c = LoadOne("shader = \"directional\"\n[[object]]\n[[object]]\n");
  ASSERT_EQ(c.scene.objects.size(), 2u);
  const Object defaults;
  EXPECT_EQ(c.scene.objects[1].model.translate, defaults.model.translate);
  EXPECT_EQ(c.scene.objects[1].model.scale, defaults.model.scale);
  EXPECT_EQ(c.scene.objects[1].quad.size, defaults.quad.size);
  EXPECT_EQ(c.scene.objects[1].quad.color_a, defaults.quad.color_a);
}

TEST_F(CaseFileTest, ObjectTablesTakeTheKeysOfTheTopLevelOnes) {
  const CaseSpec c = LoadOne(R"(shader = "directional"
[[object]]
[object.model]
rotate = [0, 0, 45]
scale = [2, 1, 1]
[object.quad]
size = [1, 0.5]
tessellation = [4, 2]
color = "gradient"
color_a = [1, 0, 0, 1]
color_b = [0, 0, 1, 1]
)");
  ASSERT_EQ(c.scene.objects.size(), 1u);
  const Object& o = c.scene.objects[0];
  EXPECT_EQ(o.model.rotate_degrees, glm::dvec3(0.0, 0.0, 45.0));
  EXPECT_EQ(o.model.scale, glm::dvec3(2.0, 1.0, 1.0));
  EXPECT_EQ(o.quad.size, glm::dvec2(1.0, 0.5));
  EXPECT_EQ(o.quad.tessellation_x, 4);
  EXPECT_EQ(o.quad.tessellation_y, 2);
  EXPECT_EQ(o.quad.color_field, ColorField::kGradient);
  EXPECT_EQ(o.quad.color_b, glm::dvec4(0.0, 0.0, 1.0, 1.0));
}

TEST_F(CaseFileTest, ObjectTablesMayBeWrittenAsDottedKeys) {
  const CaseSpec c = LoadOne(R"(shader = "directional"
[[object]]
model.translate = [0.4, 0, -0.8]
quad.size = [1, 1.6]
)");
  ASSERT_EQ(c.scene.objects.size(), 1u);
  EXPECT_EQ(c.scene.objects[0].model.translate, glm::dvec3(0.4, 0.0, -0.8));
  EXPECT_EQ(c.scene.objects[0].quad.size, glm::dvec2(1.0, 1.6));
}

TEST_F(CaseFileTest, TwoOverlappingObjectsWithTheDepthTest) {
  const CaseSpec c = LoadOne(R"(shader = "directional"
[depth]
test = true

[[object]]                      # drawn first, in front
[object.model]
translate = [0, 0, 0.5]
[object.quad]
color_a = [0, 1, 0, 1]

[[object]]                      # drawn second, behind: the depth test hides it
[object.model]
translate = [0.5, 0.5, -0.5]
[object.quad]
color_a = [1, 0, 0, 1]
)");
  EXPECT_TRUE(c.scene.depth_test);
  EXPECT_EQ(c.scene.clear_depth, 1.0);
  ASSERT_EQ(c.scene.objects.size(), 2u);
  EXPECT_EQ(c.scene.objects[0].model.translate, glm::dvec3(0.0, 0.0, 0.5));
  EXPECT_EQ(c.scene.objects[0].quad.color_a, glm::dvec4(0.0, 1.0, 0.0, 1.0));
  EXPECT_EQ(c.scene.objects[1].model.translate, glm::dvec3(0.5, 0.5, -0.5));
  EXPECT_EQ(c.scene.objects[1].quad.color_a, glm::dvec4(1.0, 0.0, 0.0, 1.0));
}

// --- Depth and raster -----------------------------------------------------------------------

TEST_F(CaseFileTest, DepthSetsTheTestAndTheClearDepth) {
  const CaseSpec c = LoadOne("shader = \"directional\"\n[depth]\ntest = true\nclear = 0.75\n");
  EXPECT_TRUE(c.scene.depth_test);
  EXPECT_EQ(c.scene.clear_depth, 0.75);
}

TEST_F(CaseFileTest, DepthClearMayBeGivenWithoutTheTest) {
  const CaseSpec c = LoadOne("shader = \"directional\"\n[depth]\nclear = 0\n");
  EXPECT_FALSE(c.scene.depth_test);
  EXPECT_EQ(c.scene.clear_depth, 0.0);
}

TEST_F(CaseFileTest, RasterSetsTheFirstProvokingVertex) {
  const CaseSpec c = LoadOne("shader = \"directional\"\n[raster]\nprovoking_vertex = \"first\"\n");
  EXPECT_EQ(c.scene.provoking_vertex, ProvokingVertex::kFirst);
}

TEST_F(CaseFileTest, RasterAcceptsTheLastProvokingVertex) {
  const CaseSpec c = LoadOne("shader = \"directional\"\n[raster]\nprovoking_vertex = \"last\"\n");
  EXPECT_EQ(c.scene.provoking_vertex, ProvokingVertex::kLast);
}

// --- Lights: space, attenuation, cone -------------------------------------------------------

TEST_F(CaseFileTest, LightSpaceIsReadPerLight) {
  const CaseSpec c = LoadOne(R"(shader = "directional"
[[light]]
space = "object"
[[light]]
space = "eye"
[[light]]
space = "world"
)");
  ASSERT_EQ(c.scene.lights.size(), 3u);
  EXPECT_EQ(c.scene.lights[0].space, LightSpace::kObject);
  EXPECT_EQ(c.scene.lights[1].space, LightSpace::kEye);
  EXPECT_EQ(c.scene.lights[2].space, LightSpace::kWorld);
}

TEST_F(CaseFileTest, LightAttenuationIsConstantLinearQuadratic) {
  const CaseSpec c = LoadOne(R"(shader = "directional"
[[light]]
kind = "point"
position = [0, 1, 2]
attenuation = [0.5, 0.25, 0.125]
)");
  EXPECT_EQ(c.scene.lights.at(0).attenuation, glm::dvec3(0.5, 0.25, 0.125));
  EXPECT_EQ(c.scene.lights.at(0).position, glm::dvec3(0.0, 1.0, 2.0));
}

TEST_F(CaseFileTest, LightAttenuationMayHaveANegativeLinearTerm) {
  const CaseSpec c = LoadOne("shader = \"directional\"\n[[light]]\nattenuation = [1, -0.5, 0]\n");
  EXPECT_EQ(c.scene.lights.at(0).attenuation, glm::dvec3(1.0, -0.5, 0.0));
}

TEST_F(CaseFileTest, LightAttenuationMayBeAllZero) {
  const CaseSpec c = LoadOne("shader = \"directional\"\n[[light]]\nattenuation = [0, 0, 0]\n");
  EXPECT_EQ(c.scene.lights.at(0).attenuation, glm::dvec3(0.0));
}

TEST_F(CaseFileTest, SpotConeDirectionIsNormalised) {
  const CaseSpec c = LoadOne(R"(shader = "directional"
[[light]]
kind = "spot"
cone_direction = [0, -3, -4]
)");
  const glm::dvec3 d = c.scene.lights.at(0).cone_direction;
  EXPECT_EQ(d.x, 0.0);
  EXPECT_DOUBLE_EQ(d.y, -0.6);
  EXPECT_DOUBLE_EQ(d.z, -0.8);
}

TEST_F(CaseFileTest, SpotCutoffAndExponentAreRead) {
  const CaseSpec c = LoadOne(R"(shader = "directional"
[[light]]
kind = "spot"
cutoff = 12.5
exponent = 0
)");
  EXPECT_EQ(c.scene.lights.at(0).cutoff_degrees, 12.5);
  EXPECT_EQ(c.scene.lights.at(0).exponent, 0.0);
}

TEST_F(CaseFileTest, SpotCutoffMayBeAHalfTurn) {
  const CaseSpec c =
      LoadOne("shader = \"directional\"\n[[light]]\nkind = \"spot\"\ncutoff = 180\n");
  EXPECT_EQ(c.scene.lights.at(0).cutoff_degrees, 180.0);
}

// --- Reference options and expectations -----------------------------------------------------

TEST_F(CaseFileTest, ReferenceOptionsAreReadAsTheirCorrections) {
  const CaseSpec c = LoadOne(R"(shader = "directional"
[reference]
renormalize_normal = true
gate_specular = "true"
)");
  EXPECT_EQ(c.corrections, (reference::CorrectionSet{reference::Correction::kRenormalizeNormal,
                                                      reference::Correction::kGateSpecular}));
}

TEST_F(CaseFileTest, ReferenceOptionLeavingItsPartAsWrittenCorrectsNothing) {
  const CaseSpec c = LoadOne(R"(shader = "directional"
[reference]
renormalize_normal = false
gate_specular = "false"
)");
  EXPECT_TRUE(c.corrections.empty());
}

TEST_F(CaseFileTest, ReferenceOptionOfAPartTheModelLacksIsAnErrorAtItsKey) {
  EXPECT_EQ(ErrorOf("shader = \"directional\"\n[reference]\n  normal_transform = "
                    "\"inverse_transpose\"\n"),
            ":3:3: reference model 'directional' has no part normal_transform corrects "
            "(normal.matrix = \"mat3(model_view)\")");
}

TEST_F(CaseFileTest, ReferenceProvokingVertexIsKeptForTheRunner) {
  const CaseSpec c =
      LoadOne("shader = \"directional\"\n[reference]\nprovoking_vertex = \"first\"\n");
  EXPECT_EQ(c.reference_provoking_vertex, ProvokingVertex::kFirst);
  EXPECT_TRUE(c.corrections.empty());
  EXPECT_EQ(c.scene.provoking_vertex, ProvokingVertex::kLast);  // the GPU's stays [raster]'s
}

TEST_F(CaseFileTest, ReferenceOptionsApplyToEverySweptCase) {
  auto cases = Load("x.toml", R"(shader = "directional"
[reference]
renormalize_normal = true
[sweep]
"material.shininess" = [8, 64]
)");
  ASSERT_TRUE(cases) << cases.error().message;
  ASSERT_EQ(cases->size(), 2u);
  EXPECT_TRUE(cases->at(1).corrections.Has(reference::Correction::kRenormalizeNormal));
}

TEST_F(CaseFileTest, ExpectXfailKeepsTheReason) {
  const CaseSpec c = LoadOne(R"(shader = "directional"
[expect]
status = "xfail"
reason = "the slide's shader never renormalises the interpolated normal"
)");
  EXPECT_TRUE(c.expect_xfail);
  EXPECT_EQ(c.expect_reason, "the slide's shader never renormalises the interpolated normal");
}

TEST_F(CaseFileTest, ExpectPassIsTheDefaultWrittenOut) {
  const CaseSpec c = LoadOne("shader = \"directional\"\n[expect]\nstatus = \"pass\"\n");
  EXPECT_FALSE(c.expect_xfail);
  EXPECT_EQ(c.expect_reason, "");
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

TEST_F(CaseFileTest, SweepOfAnObjectChangesOnlyThatObject) {
  auto cases = Load("x.toml", R"(shader = "directional"
[[object]]
[[object]]
[sweep]
"object.1.model.translate" = [[0, 0, -1], [0, 0, 1]]
)");
  ASSERT_TRUE(cases) << cases.error().message;
  ASSERT_EQ(cases->size(), 2u);
  EXPECT_EQ((*cases)[1].id, "directional/x[object.1.model.translate=[0,0,1]]");
  EXPECT_EQ((*cases)[1].scene.objects.at(0).model.translate, glm::dvec3(0.0));
  EXPECT_EQ((*cases)[1].scene.objects.at(1).model.translate, glm::dvec3(0.0, 0.0, 1.0));
}

TEST_F(CaseFileTest, SweepAcceptsAnUnquotedObjectPath) {
  auto cases = Load("x.toml", R"(shader = "directional"
[[object]]
[sweep]
object.0.quad.normals = ["flat", "cap"]
)");
  ASSERT_TRUE(cases) << cases.error().message;
  ASSERT_EQ(cases->size(), 2u);
  EXPECT_EQ((*cases)[1].id, "directional/x[object.0.quad.normals=cap]");
  EXPECT_EQ((*cases)[1].scene.objects.at(0).quad.normal_field, NormalField::kCap);
}

TEST_F(CaseFileTest, SweepOfTheDepthTestPrintsBooleans) {
  auto cases =
      Load("x.toml", "shader = \"directional\"\n[sweep]\n\"depth.test\" = [false, true]\n");
  ASSERT_TRUE(cases) << cases.error().message;
  ASSERT_EQ(cases->size(), 2u);
  EXPECT_EQ((*cases)[0].id, "directional/x[depth.test=false]");
  EXPECT_TRUE((*cases)[1].scene.depth_test);
}

TEST_F(CaseFileTest, SweepOfTheProvokingVertex) {
  auto cases = Load("x.toml", R"(shader = "directional"
[sweep]
"raster.provoking_vertex" = ["last", "first"]
)");
  ASSERT_TRUE(cases) << cases.error().message;
  ASSERT_EQ(cases->size(), 2u);
  EXPECT_EQ((*cases)[1].id, "directional/x[raster.provoking_vertex=first]");
  EXPECT_EQ((*cases)[1].scene.provoking_vertex, ProvokingVertex::kFirst);
}

TEST_F(CaseFileTest, SweepOfTheSpotCutoff) {
  auto cases = Load("x.toml", R"(shader = "directional"
[[light]]
kind = "spot"
[sweep]
"light.cutoff" = { from = 10, to = 30, steps = 3 }
)");
  ASSERT_TRUE(cases) << cases.error().message;
  ASSERT_EQ(cases->size(), 3u);
  EXPECT_EQ((*cases)[1].id, "directional/x[light.cutoff=20]");
  EXPECT_EQ((*cases)[1].scene.lights.at(0).cutoff_degrees, 20.0);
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

TEST_F(CaseFileTest, EveryCaseFileOfTheProjectLoads) {
  auto bindings = LoadBindings(std::filesystem::path(SHADECHECK_SOURCE_DIR) / "shaders");
  ASSERT_TRUE(bindings) << bindings.error().message;
  auto cases = LoadCases(std::filesystem::path(SHADECHECK_SOURCE_DIR) / "cases", *bindings);
  ASSERT_TRUE(cases) << cases.error().message;
  EXPECT_THAT(*cases, Not(IsEmpty()));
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

TEST_F(CaseFileTest, TheDocsDepthExampleLoads) {
  auto bindings = LoadBindings(std::filesystem::path(SHADECHECK_SOURCE_DIR) / "shaders");
  ASSERT_TRUE(bindings) << bindings.error().message;
  const std::string example = DocsExample("### Two objects and the depth test");
  ASSERT_FALSE(example.empty());
  folder_.Write("smooth/depth_overlap.toml", example);
  auto cases = LoadCases(folder_.root(), *bindings);
  ASSERT_TRUE(cases) << cases.error().message;
  ASSERT_EQ(cases->size(), 1u);
  const Scene& scene = cases->at(0).scene;
  EXPECT_EQ(cases->at(0).id, "smooth/depth_overlap");
  EXPECT_TRUE(scene.depth_test);
  ASSERT_EQ(scene.objects.size(), 2u);
  EXPECT_GT(scene.objects[0].model.translate.z, scene.objects[1].model.translate.z);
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

// Numbers that load but make no sense are refused where they are written, not at run time: every
// number reaches the GPU as a 32-bit float, and a length is squared there too.
TEST_F(CaseFileTest, ALengthWhoseSquareIsNoFloatIsAnError) {
  EXPECT_EQ(ErrorOf("shader = \"directional\"\n[quad]\nsize = [1e300, 1e300]\n"),
            ":3:9: quad.size[0] must be at most 1e+19 in magnitude (a length, whose square must "
            "be a finite 32-bit float), got 1e+300");
  EXPECT_EQ(
      ErrorOf("shader = \"directional\"\n[camera]\nprojection = \"orthographic\"\nnear = 1e308\n"),
      ":4:8: camera.near must be at most 1e+19 in magnitude (a length, whose square must be a "
      "finite 32-bit float), got 1e+308");
  EXPECT_EQ(
      ErrorOf("shader = \"directional\"\n[[light]]\nkind = \"point\"\nposition = [0, -2e19, 1]\n"),
      ":4:16: light.position[1] must be at most 1e+19 in magnitude (a length, whose "
      "square must be a finite 32-bit float), got -2e+19");
}

TEST_F(CaseFileTest, ANumberBeyondTheFloatRangeIsAnError) {
  EXPECT_EQ(ErrorOf("shader = \"directional\"\n[material]\nshininess = 1e39\n"),
            ":3:13: material.shininess must be a finite 32-bit float (at most 3.40282e+38 in "
            "magnitude), got 1e+39");
  EXPECT_EQ(ErrorOf("shader = \"ambient\"\n[uniforms]\nAmbient = [0.5, 0.5, -1e39, 1]\n"),
            ":3:22: uniforms.Ambient[2] must be a finite 32-bit float (at most 3.40282e+38 in "
            "magnitude), got -1e+39");
}

// A large length that stays within the rule still loads.
TEST_F(CaseFileTest, ALengthOfTheLimitLoads) {
  EXPECT_EQ(ErrorOf("shader = \"directional\"\n[quad]\nsize = [1e19, 1]\n"), "loaded");
}

// A case file that cannot be read is named, not left out: before, a symbolic link loop gave
// "no case matches --filter ''".
TEST_F(CaseFileTest, ACaseFileThatIsASymbolicLinkLoopIsAnError) {
  folder_.Write("a.toml", "shader = \"ambient\"\n");
  std::filesystem::create_symlink("loop.toml", folder_.root() / "loop.toml");
  const auto cases = LoadCases(folder_.root(), bindings_);
  ASSERT_FALSE(cases);
  EXPECT_EQ(cases.error().message,
            (folder_.root() / "loop.toml").string() + ": a symbolic link loop");
}

TEST_F(CaseFileTest, ACaseFileThatIsALinkToNothingIsAnError) {
  std::filesystem::create_directories(folder_.root() / "sub");
  std::filesystem::create_symlink("gone.toml", folder_.root() / "sub" / "b.toml");
  const auto cases = LoadCases(folder_.root(), bindings_);
  ASSERT_FALSE(cases);
  EXPECT_EQ(cases.error().message,
            (folder_.root() / "sub" / "b.toml").string() + ": a symbolic link to nothing");
}

TEST_F(CaseFileTest, ALinkToACaseFileIsRead) {
  folder_.Write("real/a.toml", "shader = \"ambient\"\n");
  std::filesystem::create_symlink("real/a.toml", folder_.root() / "b.toml");
  EXPECT_EQ(Ids(), (std::vector<std::string>{"ambient/b", "ambient/real/a"}));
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

TEST_F(CaseFileTest, TopLevelModelWithObjectsIsAnError) {
  EXPECT_EQ(ErrorOf("shader = \"directional\"\n[model]\nscale = [2, 2, 2]\n[[object]]\n"),
            ":2:1: top-level [model] and [[object]] exclude each other; give each [[object]] its "
            "own [object.model]");
}

TEST_F(CaseFileTest, TopLevelQuadWithObjectsIsAnError) {
  EXPECT_EQ(ErrorOf("shader = \"directional\"\n[[object]]\n[quad]\nsize = [1, 1]\n"),
            ":3:1: top-level [quad] and [[object]] exclude each other; give each [[object]] its "
            "own [object.quad]");
}

TEST_F(CaseFileTest, EmptyObjectListIsAnError) {
  EXPECT_EQ(ErrorOf("shader = \"directional\"\nobject = []\n"), ":2:10: object must not be empty");
}

TEST_F(CaseFileTest, SingleObjectTableIsAnError) {
  EXPECT_EQ(ErrorOf("shader = \"directional\"\n[object]\nmodel = {}\n"),
            ":2:1: object must be an array of tables ([[object]]), not a table");
}

TEST_F(CaseFileTest, ObjectThatIsNotATableIsAnError) {
  EXPECT_EQ(ErrorOf("shader = \"directional\"\nobject = [{}, 3]\n"),
            ":2:15: object.1 must be a table, not an integer");
}

TEST_F(CaseFileTest, UnknownKeyInAnObjectIsAnError) {
  EXPECT_EQ(ErrorOf("shader = \"directional\"\n[[object]]\nlight = {}\n"),
            ":3:1: unknown key 'light' in [[object]]");
}

TEST_F(CaseFileTest, UnknownKeyInAnObjectsQuadIsAnError) {
  EXPECT_EQ(ErrorOf("shader = \"directional\"\n[[object]]\n[object.quad]\ncolour = \"checker\"\n"),
            ":4:1: unknown key 'colour' in [object.quad]");
}

TEST_F(CaseFileTest, ObjectModelThatIsNotATableIsAnError) {
  EXPECT_EQ(ErrorOf("shader = \"directional\"\n[[object]]\nmodel = [1, 2, 3]\n"),
            ":3:9: object.0.model must be a table, not an array");
}

TEST_F(CaseFileTest, BadObjectValueNamesTheObject) {
  EXPECT_EQ(ErrorOf(R"(shader = "directional"
[[object]]
[[object]]
[object.model]
scale = [1, 0, 1]
)"),
            ":5:13: object.1.model.scale[1] must not be zero");
}

TEST_F(CaseFileTest, DepthTestThatIsNotABooleanIsAnError) {
  EXPECT_EQ(ErrorOf("shader = \"directional\"\n[depth]\ntest = 1\n"),
            ":3:8: depth.test must be a boolean, not an integer");
}

TEST_F(CaseFileTest, DepthClearOutsideTheUnitIntervalIsAnError) {
  EXPECT_EQ(ErrorOf("shader = \"directional\"\n[depth]\nclear = 1.5\n"),
            ":3:9: depth.clear must be in [0, 1], got 1.5");
}

TEST_F(CaseFileTest, UnknownKeyInDepthIsAnError) {
  EXPECT_EQ(ErrorOf("shader = \"directional\"\n[depth]\nfunc = \"less\"\n"),
            ":3:1: unknown key 'func' in [depth]");
}

TEST_F(CaseFileTest, UnknownProvokingVertexIsAnError) {
  EXPECT_EQ(ErrorOf("shader = \"directional\"\n[raster]\nprovoking_vertex = \"middle\"\n"),
            ":3:20: raster.provoking_vertex must be \"last\" or \"first\", not \"middle\"");
}

TEST_F(CaseFileTest, UnknownLightSpaceIsAnError) {
  EXPECT_EQ(ErrorOf("shader = \"directional\"\n[[light]]\nspace = \"camera\"\n"),
            ":3:9: light.space must be \"world\", \"object\" or \"eye\", not \"camera\"");
}

TEST_F(CaseFileTest, AttenuationOfTwoNumbersIsAnError) {
  EXPECT_EQ(ErrorOf("shader = \"directional\"\n[[light]]\nattenuation = [1, 0]\n"),
            ":3:15: light.attenuation must be an array of 3 numbers, got 2");
}

TEST_F(CaseFileTest, ZeroConeDirectionIsAnError) {
  EXPECT_EQ(ErrorOf("shader = \"directional\"\n[[light]]\ncone_direction = [0, 0, 0]\n"),
            ":3:18: light.cone_direction must not be zero");
}

TEST_F(CaseFileTest, CutoffBeyondAHalfTurnIsAnError) {
  EXPECT_EQ(ErrorOf("shader = \"directional\"\n[[light]]\ncutoff = 190\n"),
            ":3:10: light.cutoff must be in [0, 180], got 190");
}

TEST_F(CaseFileTest, NegativeCutoffIsAnError) {
  EXPECT_EQ(ErrorOf("shader = \"directional\"\n[[light]]\ncutoff = -1\n"),
            ":3:10: light.cutoff must be in [0, 180], got -1");
}

TEST_F(CaseFileTest, NegativeSpotExponentIsAnError) {
  EXPECT_EQ(ErrorOf("shader = \"directional\"\n[[light]]\nexponent = -2\n"),
            ":3:12: light.exponent must not be negative, got -2");
}

TEST_F(CaseFileTest, ReferenceOptionOfAnotherTypeIsAnError) {
  EXPECT_EQ(ErrorOf("shader = \"directional\"\n[reference]\ngate_specular = [\"true\"]\n"),
            ":3:17: reference.gate_specular must be a string or a boolean, not an array");
}

TEST_F(CaseFileTest, ReferenceOptionOtherThanItsValuesIsAnError) {
  EXPECT_EQ(ErrorOf("shader = \"directional\"\n[reference]\nrenormalize_normal = \"1\"\n"),
            ":3:22: reference.renormalize_normal must be \"false\", \"true\" or "
            "\"fragment_only\", not \"1\"");
}

TEST_F(CaseFileTest, UnknownReferenceOptionIsAnError) {
  EXPECT_EQ(ErrorOf("shader = \"directional\"\n[reference]\nlimit = 2\n"),
            ":3:1: unknown key 'limit' in [reference]");
}

TEST_F(CaseFileTest, ReferenceProvokingVertexOtherThanFirstOrLastIsAnError) {
  EXPECT_EQ(ErrorOf("shader = \"directional\"\n[reference]\nprovoking_vertex = \"middle\"\n"),
            ":3:20: reference.provoking_vertex must be \"last\" or \"first\", not \"middle\"");
}

TEST_F(CaseFileTest, ReferenceProvokingVertexThatIsNotAStringIsAnError) {
  EXPECT_EQ(ErrorOf("shader = \"directional\"\n[reference]\nprovoking_vertex = true\n"),
            ":3:20: reference.provoking_vertex must be a string, not a boolean");
}

TEST_F(CaseFileTest, ReferenceThatIsNotATableIsAnError) {
  EXPECT_EQ(ErrorOf("shader = \"directional\"\nreference = \"phong\"\n"),
            ":2:13: reference must be a table, not a string");
}

TEST_F(CaseFileTest, XfailWithoutAReasonIsAnError) {
  EXPECT_EQ(ErrorOf("shader = \"directional\"\n[expect]\nstatus = \"xfail\"\n"),
            ":3:10: expect.status = \"xfail\" needs expect.reason");
}

TEST_F(CaseFileTest, EmptyReasonIsAnError) {
  EXPECT_EQ(ErrorOf("shader = \"directional\"\n[expect]\nstatus = \"xfail\"\nreason = \" \"\n"),
            ":4:10: expect.reason must not be empty");
}

TEST_F(CaseFileTest, ReasonOfTwoLinesIsAnError) {
  EXPECT_EQ(ErrorOf("shader = \"directional\"\n[expect]\nstatus = \"xfail\"\nreason = \"a\\nb\"\n"),
            ":4:10: expect.reason must be one line");
}

TEST_F(CaseFileTest, ReasonThatIsNotAStringIsAnError) {
  EXPECT_EQ(ErrorOf("shader = \"directional\"\n[expect]\nstatus = \"xfail\"\nreason = 3\n"),
            ":4:10: expect.reason must be a string, not an integer");
}

TEST_F(CaseFileTest, ReasonWithoutXfailIsAnError) {
  EXPECT_EQ(ErrorOf("shader = \"directional\"\n[expect]\nreason = \"flaky\"\n"),
            ":3:10: expect.reason needs expect.status = \"xfail\"");
}

TEST_F(CaseFileTest, UnknownExpectStatusIsAnError) {
  EXPECT_EQ(ErrorOf("shader = \"directional\"\n[expect]\nstatus = \"fail\"\n"),
            ":3:10: expect.status must be \"pass\", \"xfail\" or \"golden\", not \"fail\"");
}

TEST_F(CaseFileTest, UnknownKeyInExpectIsAnError) {
  EXPECT_EQ(ErrorOf("shader = \"directional\"\n[expect]\nstatus = \"xfail\"\nwhy = \"x\"\n"),
            ":4:1: unknown key 'why' in [expect]");
}

TEST_F(CaseFileTest, SweepOfAMissingObjectIsAnError) {
  EXPECT_EQ(ErrorOf(R"(shader = "directional"
[[object]]
[sweep]
"object.1.model.translate" = [[0, 0, 0], [1, 0, 0]]
)"),
            ":4:1: sweep key 'object.1.model.translate' needs at least 2 [[object]] tables, the "
            "file has 1");
}

TEST_F(CaseFileTest, SweepOfAnObjectInAFileWithoutObjectsIsAnError) {
  EXPECT_EQ(ErrorOf("shader = \"directional\"\n[sweep]\n\"object.0.quad.amplitude\" = [0, 0.5]\n"),
            ":3:1: sweep key 'object.0.quad.amplitude' needs at least 1 [[object]] tables, the "
            "file has 0");
}

TEST_F(CaseFileTest, SweepOfTheTopLevelModelInAFileWithObjectsIsAnError) {
  EXPECT_EQ(
      ErrorOf("shader = \"directional\"\n[[object]]\n[sweep]\n\"model.scale\" = [[1, 1, 1]]\n"),
      ":4:1: sweep key 'model.scale' does not apply to a file with [[object]]; sweep "
      "'object.N.model.scale'");
}

TEST_F(CaseFileTest, SweepOfAnObjectNumberWithALeadingZeroIsUnknown) {
  EXPECT_EQ(ErrorOf("shader = \"directional\"\n[[object]]\n[sweep]\n\"object.00.quad.size\" = [[1, "
                    "1]]\n"),
            ":4:1: unknown sweep key 'object.00.quad.size'");
}

TEST_F(CaseFileTest, SweepOfAnObjectWithoutItsNumberIsUnknown) {
  EXPECT_EQ(ErrorOf("shader = \"directional\"\n[[object]]\n[sweep]\n\"object.quad.size\" = [[1, "
                    "1]]\n"),
            ":4:1: unknown sweep key 'object.quad.size'");
}

TEST_F(CaseFileTest, SweepOfAReferenceOptionIsUnknown) {
  EXPECT_EQ(ErrorOf("shader = \"directional\"\n[sweep]\n\"reference.gate_specular\" = [true, "
                    "false]\n"),
            ":3:1: unknown sweep key 'reference.gate_specular'");
}

TEST_F(CaseFileTest, SweepOfTheExpectationIsUnknown) {
  EXPECT_EQ(ErrorOf("shader = \"directional\"\n[sweep]\n\"expect.status\" = [\"pass\"]\n"),
            ":3:1: unknown sweep key 'expect.status'");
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
