#include "reference/directional_model.h"

#include <memory>
#include <vector>

#include <glm/glm.hpp>
#include <gtest/gtest.h>

namespace shadecheck::reference {
namespace {

constexpr double kTolerance = 1e-15;  // a few ULP of values near 1; the arithmetic is in double

// Identity transforms, a white light along the normal, no ambient, specular off (Strength 0).
ValueMap BaseUniforms() {
  return {
      {"MVPMatrix", Value::Mat4(glm::dmat4(1.0))},
      {"NormalMatrix", Value::Mat3(glm::dmat3(1.0))},
      {"LightDirection", Value::Vec3({0.0, 0.0, 1.0})},
      {"HalfVector", Value::Vec3({0.0, 0.0, 1.0})},
      {"Ambient", Value::Vec3({0.0, 0.0, 0.0})},
      {"LightColor", Value::Vec3({1.0, 1.0, 1.0})},
      {"Shininess", Value::Float(1.0)},
      {"Strength", Value::Float(0.0)},
  };
}

// A vertex at the origin with normal (0,0,1) and colour `color`.
Vertex Facing(glm::vec4 color) {
  return Vertex{glm::vec4(0.0f, 0.0f, 0.0f, 1.0f), glm::vec3(0.0f, 0.0f, 1.0f), color};
}

// The fragment colour of `vertex` shaded with its own varyings (no interpolation).
glm::dvec4 Shade(const ValueMap& uniforms, const Vertex& vertex, const ModelOptions& options = {}) {
  const auto model = MakeDirectionalModel(uniforms, options);
  EXPECT_TRUE(model) << model.error().message;
  std::vector<double> varyings((*model)->varyings().size());
  (*model)->Vertex(vertex, varyings.data());
  return (*model)->Fragment(varyings.data());
}

TEST(DirectionalModelTest, DiffuseIsTheCosineBetweenNormalAndLight) {
  // N = (0,0,1), L = (0,0.6,0.8): N·L = 0.8; rgb = 0.5 · (0 + 1 · 0.8) = 0.4.
  ValueMap uniforms = BaseUniforms();
  uniforms["LightDirection"] = Value::Vec3({0.0, 0.6, 0.8});
  const glm::dvec4 color = Shade(uniforms, Facing(glm::vec4(0.5f, 0.5f, 0.5f, 1.0f)));
  EXPECT_NEAR(color.r, 0.4, kTolerance);
  EXPECT_NEAR(color.g, 0.4, kTolerance);
  EXPECT_NEAR(color.b, 0.4, kTolerance);
}

TEST(DirectionalModelTest, BacklitSurfaceGetsNoDiffuseButStillSpecular) {
  // L = (0,0,-1): N·L = -1, diffuse 0. H = (0,0.6,0.8): N·H = 0.8, specular 0.8^1 · 1 = 0.8,
  // not gated by the diffuse term: rgb = 0.5 · 0 + 0.8.
  ValueMap uniforms = BaseUniforms();
  uniforms["LightDirection"] = Value::Vec3({0.0, 0.0, -1.0});
  uniforms["HalfVector"] = Value::Vec3({0.0, 0.6, 0.8});
  uniforms["Strength"] = Value::Float(1.0);
  const glm::dvec4 color = Shade(uniforms, Facing(glm::vec4(0.5f, 0.5f, 0.5f, 1.0f)));
  EXPECT_NEAR(color.r, 0.8, kTolerance);
}

TEST(DirectionalModelTest, SpecularIsRaisedToTheShininessAndScaledByStrength) {
  // N·H = 0.8, Shininess 2, Strength 0.5: 0.8^2 · 0.5 = 0.32, added to a black surface's 0.
  ValueMap uniforms = BaseUniforms();
  uniforms["HalfVector"] = Value::Vec3({0.0, 0.6, 0.8});
  uniforms["Shininess"] = Value::Float(2.0);
  uniforms["Strength"] = Value::Float(0.5);
  const glm::dvec4 color = Shade(uniforms, Facing(glm::vec4(0.0f, 0.0f, 0.0f, 1.0f)));
  EXPECT_NEAR(color.r, 0.32, kTolerance);
}

TEST(DirectionalModelTest, SpecularIsZeroWhenTheHalfVectorFacesAway) {
  // N·H = -1 clamps to 0 and pow(0, 16) = 0: only ambient 0.25 + diffuse 1 remain,
  // rgb = 0.5 · 1.25 = 0.625.
  ValueMap uniforms = BaseUniforms();
  uniforms["HalfVector"] = Value::Vec3({0.0, 0.0, -1.0});
  uniforms["Ambient"] = Value::Vec3({0.25, 0.25, 0.25});
  uniforms["Shininess"] = Value::Float(16.0);
  uniforms["Strength"] = Value::Float(1.0);
  const glm::dvec4 color = Shade(uniforms, Facing(glm::vec4(0.5f, 0.5f, 0.5f, 1.0f)));
  EXPECT_EQ(color.r, 0.625);
}

TEST(DirectionalModelTest, LightColourScalesDiffuseAndSpecular) {
  // LightColor (0.5, 1, 0), N·L = N·H = 1, Strength 0.25, white surface:
  // rgb = 1 · (0 + c · 1) + c · 1 · 0.25 = 1.25 · c = (0.625, 1.25 -> 1, 0).
  ValueMap uniforms = BaseUniforms();
  uniforms["LightColor"] = Value::Vec3({0.5, 1.0, 0.0});
  uniforms["Strength"] = Value::Float(0.25);
  const glm::dvec4 color = Shade(uniforms, Facing(glm::vec4(1.0f)));
  EXPECT_EQ(color.r, 0.625);
  EXPECT_EQ(color.g, 1.0);
  EXPECT_EQ(color.b, 0.0);
}

TEST(DirectionalModelTest, LightSaturatesAtOnePerChannel) {
  // Ambient 0.5 + diffuse 0.8 = 1.3 scattered; colour (1, 0.5, 0.25):
  // rgb = (min(1.3, 1), 0.65, 0.325).
  ValueMap uniforms = BaseUniforms();
  uniforms["LightDirection"] = Value::Vec3({0.0, 0.6, 0.8});
  uniforms["Ambient"] = Value::Vec3({0.5, 0.5, 0.5});
  const glm::dvec4 color = Shade(uniforms, Facing(glm::vec4(1.0f, 0.5f, 0.25f, 1.0f)));
  EXPECT_EQ(color.r, 1.0);
  EXPECT_NEAR(color.g, 0.65, kTolerance);
  EXPECT_NEAR(color.b, 0.325, kTolerance);
}

TEST(DirectionalModelTest, AlphaPassesThroughUnlit) {
  // Ambient 2 saturates rgb; alpha is the vertex colour's 0.25, neither lit nor saturated.
  ValueMap uniforms = BaseUniforms();
  uniforms["Ambient"] = Value::Vec3({2.0, 2.0, 2.0});
  const glm::dvec4 color = Shade(uniforms, Facing(glm::vec4(0.5f, 0.5f, 0.5f, 0.25f)));
  EXPECT_EQ(color.r, 1.0);
  EXPECT_EQ(color.a, 0.25);
}

TEST(DirectionalModelTest, NormalIsNormalisedInTheVertexStage) {
  // NormalMatrix 2·I makes the normal (0,0,2); normalised back to (0,0,1), so N·L = 0.8,
  // rgb = 0.5 · 0.8 = 0.4 (not 0.8).
  ValueMap uniforms = BaseUniforms();
  uniforms["NormalMatrix"] = Value::Mat3(glm::dmat3(2.0));
  uniforms["LightDirection"] = Value::Vec3({0.0, 0.6, 0.8});
  const glm::dvec4 color = Shade(uniforms, Facing(glm::vec4(0.5f, 0.5f, 0.5f, 1.0f)));
  EXPECT_NEAR(color.r, 0.4, kTolerance);
}

TEST(DirectionalModelTest, InterpolatedNormalIsNotRenormalised) {
  // Halfway between unit normals (0.6,0,0.8) and (-0.6,0,0.8) the varying is (0,0,0.8); with
  // L = (0,0,1) the shader's diffuse is 0.8 (renormalising would give 1).
  const auto model = MakeDirectionalModel(BaseUniforms());
  ASSERT_TRUE(model);
  const double varyings[kDirectionalVaryingCount] = {1.0, 1.0, 1.0, 1.0, 0.0, 0.0, 0.8};
  EXPECT_EQ((*model)->Fragment(varyings).r, 0.8);
}

TEST(DirectionalModelTest, RenormalizeNormalOptionRenormalisesTheInterpolatedNormal) {
  // The varying (0,0,0.8) of the test above renormalised to (0,0,1): diffuse 1.
  const auto model = MakeDirectionalModel(BaseUniforms(), {{"renormalize_normal", "true"}});
  ASSERT_TRUE(model) << model.error().message;
  const double varyings[kDirectionalVaryingCount] = {1.0, 1.0, 1.0, 1.0, 0.0, 0.0, 0.8};
  EXPECT_EQ((*model)->Fragment(varyings).r, 1.0);
}

TEST(DirectionalModelTest, GateSpecularOptionDropsTheSpecularWhereTheDiffuseIsZero) {
  // The back-lit surface above: diffuse 0, so the gated specular is 0 instead of 0.8.
  ValueMap uniforms = BaseUniforms();
  uniforms["LightDirection"] = Value::Vec3({0.0, 0.0, -1.0});
  uniforms["HalfVector"] = Value::Vec3({0.0, 0.6, 0.8});
  uniforms["Strength"] = Value::Float(1.0);
  const glm::dvec4 color =
      Shade(uniforms, Facing(glm::vec4(0.5f, 0.5f, 0.5f, 1.0f)), {{"gate_specular", "true"}});
  EXPECT_EQ(color.r, 0.0);
}

TEST(DirectionalModelTest, GateSpecularOptionKeepsTheSpecularWhereThereIsDiffuse) {
  // N·L = 1, N·H = 0.8, Shininess 2, Strength 0.5 on a black surface: 0.8^2 · 0.5 = 0.32, gated
  // or not.
  ValueMap uniforms = BaseUniforms();
  uniforms["HalfVector"] = Value::Vec3({0.0, 0.6, 0.8});
  uniforms["Shininess"] = Value::Float(2.0);
  uniforms["Strength"] = Value::Float(0.5);
  const glm::dvec4 color =
      Shade(uniforms, Facing(glm::vec4(0.0f, 0.0f, 0.0f, 1.0f)), {{"gate_specular", "true"}});
  EXPECT_NEAR(color.r, 0.32, kTolerance);
}

TEST(DirectionalModelTest, UnknownOptionIsAnErrorListingTheOptions) {
  const auto model = MakeDirectionalModel(BaseUniforms(), {{"normal_transform", "model_view"}});
  ASSERT_FALSE(model);
  EXPECT_EQ(model.error().message,
            "reference model 'directional' has no option 'normal_transform' (options: "
            "gate_specular, renormalize_normal)");
}

TEST(DirectionalModelTest, OptionValueOtherThanFalseOrTrueIsAnError) {
  const auto model = MakeDirectionalModel(BaseUniforms(), {{"gate_specular", "yes"}});
  ASSERT_FALSE(model);
  EXPECT_EQ(model.error().message,
            "option 'gate_specular' of reference model 'directional' takes \"false\" or "
            "\"true\", not \"yes\"");
}

TEST(DirectionalModelTest, VaryingsAreColourThenNormal) {
  ValueMap uniforms = BaseUniforms();
  uniforms["NormalMatrix"] = Value::Mat3(glm::dmat3(2.0));
  const auto model = MakeDirectionalModel(uniforms);
  ASSERT_TRUE(model);
  std::vector<double> varyings(kDirectionalVaryingCount);
  (*model)->Vertex(Facing(glm::vec4(0.25f, 0.5f, 0.75f, 1.0f)), varyings.data());
  EXPECT_EQ(varyings, (std::vector<double>{0.25, 0.5, 0.75, 1.0, 0.0, 0.0, 1.0}));
}

TEST(DirectionalModelTest, AllVaryingsAreSmooth) {
  const auto model = MakeDirectionalModel(BaseUniforms());
  ASSERT_TRUE(model);
  EXPECT_EQ((*model)->varyings(),
            std::vector<Interpolation>(kDirectionalVaryingCount, Interpolation::kSmooth));
}

TEST(DirectionalModelTest, PositionIsTheMvpTimesTheVertexPosition) {
  // A translation by (1,2,3) moves (1,1,1,1) to (2,3,4,1).
  glm::dmat4 mvp(1.0);
  mvp[3] = glm::dvec4(1.0, 2.0, 3.0, 1.0);
  ValueMap uniforms = BaseUniforms();
  uniforms["MVPMatrix"] = Value::Mat4(mvp);
  const auto model = MakeDirectionalModel(uniforms);
  ASSERT_TRUE(model);
  std::vector<double> varyings(kDirectionalVaryingCount);
  Vertex vertex = Facing(glm::vec4(1.0f));
  vertex.position = glm::vec4(1.0f);
  EXPECT_EQ((*model)->Vertex(vertex, varyings.data()), glm::dvec4(2.0, 3.0, 4.0, 1.0));
}

TEST(DirectionalModelTest, IsNamedDirectional) {
  const auto model = MakeDirectionalModel(BaseUniforms());
  ASSERT_TRUE(model);
  EXPECT_EQ((*model)->name(), "directional");
}

TEST(DirectionalModelTest, MissingUniformIsAnErrorNamingIt) {
  ValueMap uniforms = BaseUniforms();
  uniforms.erase("Shininess");
  const auto model = MakeDirectionalModel(uniforms);
  ASSERT_FALSE(model);
  EXPECT_EQ(model.error().message,
            "reference model 'directional' needs uniform 'Shininess' (float)");
}

TEST(DirectionalModelTest, UniformOfTheWrongTypeIsAnErrorNamingIt) {
  ValueMap uniforms = BaseUniforms();
  uniforms["NormalMatrix"] = Value::Mat4(glm::dmat4(1.0));
  const auto model = MakeDirectionalModel(uniforms);
  ASSERT_FALSE(model);
  EXPECT_EQ(model.error().message,
            "reference model 'directional' needs uniform 'NormalMatrix' (mat3)");
}

}  // namespace
}  // namespace shadecheck::reference
