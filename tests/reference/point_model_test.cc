#include "reference/point_model.h"

#include <memory>
#include <vector>

#include <glm/glm.hpp>
#include <gtest/gtest.h>

namespace shadecheck::reference {
namespace {

constexpr double kTolerance = 1e-15;  // a few ULP of values near 1; the arithmetic is in double

// Identity transforms; a white light at (0,0,2), straight above the origin, unattenuated
// (constant 1); the eye along +z; no ambient; specular off (Strength 0).
ValueMap BaseUniforms() {
  return {
      {"MVPMatrix", Value::Mat4(glm::dmat4(1.0))},
      {"MVMatrix", Value::Mat4(glm::dmat4(1.0))},
      {"NormalMatrix", Value::Mat3(glm::dmat3(1.0))},
      {"Ambient", Value::Vec3({0.0, 0.0, 0.0})},
      {"LightColor", Value::Vec3({1.0, 1.0, 1.0})},
      {"LightPosition", Value::Vec3({0.0, 0.0, 2.0})},
      {"Shininess", Value::Float(1.0)},
      {"Strength", Value::Float(0.0)},
      {"EyeDirection", Value::Vec3({0.0, 0.0, 1.0})},
      {"ConstantAttenuation", Value::Float(1.0)},
      {"LinearAttenuation", Value::Float(0.0)},
      {"QuadraticAttenuation", Value::Float(0.0)},
  };
}

// A translation by `t`.
glm::dmat4 Translation(const glm::dvec3& t) {
  glm::dmat4 m(1.0);
  m[3] = glm::dvec4(t, 1.0);
  return m;
}

// A vertex at the origin with normal (0,0,1) and colour `color`.
Vertex Facing(glm::vec4 color) {
  return Vertex{glm::vec4(0.0f, 0.0f, 0.0f, 1.0f), glm::vec3(0.0f, 0.0f, 1.0f), color};
}

// The fragment colour of `vertex` shaded with its own varyings (no interpolation).
glm::dvec4 Shade(const ValueMap& uniforms, const Vertex& vertex, const ModelOptions& options = {}) {
  const auto model = MakePointModel(uniforms, options);
  EXPECT_TRUE(model) << model.error().message;
  std::vector<double> varyings((*model)->varyings().size());
  (*model)->Vertex(vertex, varyings.data());
  return (*model)->Fragment(varyings.data());
}

TEST(PointModelTest, DiffuseIsTheCosineTowardTheLight) {
  // Light at (0,1.2,1.6): distance 2, direction (0,0.6,0.8), N·L = 0.8; rgb = 0.5 · 0.8 = 0.4.
  ValueMap uniforms = BaseUniforms();
  uniforms["LightPosition"] = Value::Vec3({0.0, 1.2, 1.6});
  const glm::dvec4 color = Shade(uniforms, Facing(glm::vec4(0.5f, 0.5f, 0.5f, 1.0f)));
  EXPECT_NEAR(color.r, 0.4, kTolerance);
}

TEST(PointModelTest, LightIsAttenuatedByItsDistance) {
  // Distance 2 with c = 1, l = 0.5, q = 0.25: attenuation 1 / (1 + 1 + 1) = 1/3; N·L = 1, so a
  // white surface gets 1 · (0 + 1 · 1 · 1/3) = 1/3.
  ValueMap uniforms = BaseUniforms();
  uniforms["LinearAttenuation"] = Value::Float(0.5);
  uniforms["QuadraticAttenuation"] = Value::Float(0.25);
  const glm::dvec4 color = Shade(uniforms, Facing(glm::vec4(1.0f)));
  EXPECT_EQ(color.r, 1.0 / 3.0);
}

TEST(PointModelTest, SpecularIsRaisedToTheShininessScaledByStrengthAndAttenuated) {
  // L = (0,0,1), EyeDirection (0,1,0): H = normalize(0,1,1), N·H = 1/sqrt(2); Shininess 2 gives
  // 0.5, Strength 0.5 gives 0.25, attenuation 1/2 (c = 2) gives 0.125 on a black surface.
  ValueMap uniforms = BaseUniforms();
  uniforms["EyeDirection"] = Value::Vec3({0.0, 1.0, 0.0});
  uniforms["Shininess"] = Value::Float(2.0);
  uniforms["Strength"] = Value::Float(0.5);
  uniforms["ConstantAttenuation"] = Value::Float(2.0);
  const glm::dvec4 color = Shade(uniforms, Facing(glm::vec4(0.0f, 0.0f, 0.0f, 1.0f)));
  EXPECT_NEAR(color.r, 0.125, kTolerance);
}

TEST(PointModelTest, NoSpecularWhereTheDiffuseIsZero) {
  // Light at (2,0,0), in the surface's plane: N·L = 0. H = normalize(1,0,1) still has
  // N·H = 1/sqrt(2) > 0, which with Strength 1 would add 0.71; the gate makes it 0.
  ValueMap uniforms = BaseUniforms();
  uniforms["LightPosition"] = Value::Vec3({2.0, 0.0, 0.0});
  uniforms["Strength"] = Value::Float(1.0);
  const glm::dvec4 color = Shade(uniforms, Facing(glm::vec4(0.0f, 0.0f, 0.0f, 1.0f)));
  EXPECT_EQ(color.r, 0.0);
}

TEST(PointModelTest, AmbientIsNotAttenuated) {
  // No diffuse (light in the plane), attenuation 1/4 (c = 4): rgb = 1 · 0.25, not 0.0625.
  ValueMap uniforms = BaseUniforms();
  uniforms["LightPosition"] = Value::Vec3({2.0, 0.0, 0.0});
  uniforms["Ambient"] = Value::Vec3({0.25, 0.25, 0.25});
  uniforms["ConstantAttenuation"] = Value::Float(4.0);
  const glm::dvec4 color = Shade(uniforms, Facing(glm::vec4(1.0f)));
  EXPECT_EQ(color.r, 0.25);
}

TEST(PointModelTest, AlphaPassesThroughUnlit) {
  // Ambient 2 saturates rgb at 1; alpha is the vertex colour's 0.25.
  ValueMap uniforms = BaseUniforms();
  uniforms["Ambient"] = Value::Vec3({2.0, 2.0, 2.0});
  const glm::dvec4 color = Shade(uniforms, Facing(glm::vec4(0.5f, 0.5f, 0.5f, 0.25f)));
  EXPECT_EQ(color.r, 1.0);
  EXPECT_EQ(color.a, 0.25);
}

TEST(PointModelTest, LightVectorIsFromTheEyeSpacePosition) {
  // MVMatrix moves the vertex to (0,0,-2), 4 from the light; c = 0, l = 1: attenuation
  // 1 / 4 = 0.25 (the object-space origin would give 0.5).
  ValueMap uniforms = BaseUniforms();
  uniforms["MVMatrix"] = Value::Mat4(Translation({0.0, 0.0, -2.0}));
  uniforms["ConstantAttenuation"] = Value::Float(0.0);
  uniforms["LinearAttenuation"] = Value::Float(1.0);
  const glm::dvec4 color = Shade(uniforms, Facing(glm::vec4(1.0f)));
  EXPECT_EQ(color.r, 0.25);
}

TEST(PointModelTest, InterpolatedNormalIsNotRenormalised) {
  // Halfway between unit normals (0.6,0,0.8) and (-0.6,0,0.8) the varying is (0,0,0.8); with
  // L = (0,0,1) the shader's diffuse is 0.8 (renormalising would give 1).
  const auto model = MakePointModel(BaseUniforms());
  ASSERT_TRUE(model);
  const double varyings[kPointVaryingCount] = {1.0, 1.0, 1.0, 1.0, 0.0, 0.0,
                                               0.8, 0.0, 0.0, 0.0, 1.0};
  EXPECT_EQ((*model)->Fragment(varyings).r, 0.8);
}

TEST(PointModelTest, RenormalizeNormalOptionRenormalisesTheInterpolatedNormal) {
  // The varying (0,0,0.8) of the test above renormalised to (0,0,1): diffuse 1.
  const auto model = MakePointModel(BaseUniforms(), {{"renormalize_normal", "true"}});
  ASSERT_TRUE(model) << model.error().message;
  const double varyings[kPointVaryingCount] = {1.0, 1.0, 1.0, 1.0, 0.0, 0.0,
                                               0.8, 0.0, 0.0, 0.0, 1.0};
  EXPECT_EQ((*model)->Fragment(varyings).r, 1.0);
}

TEST(PointModelTest, VaryingsAreColourNormalThenEyeSpacePosition) {
  // NormalMatrix 2·I: (0,0,2) normalised to (0,0,1); MVMatrix moves the origin to (1,2,3).
  ValueMap uniforms = BaseUniforms();
  uniforms["NormalMatrix"] = Value::Mat3(glm::dmat3(2.0));
  uniforms["MVMatrix"] = Value::Mat4(Translation({1.0, 2.0, 3.0}));
  const auto model = MakePointModel(uniforms);
  ASSERT_TRUE(model);
  std::vector<double> varyings(kPointVaryingCount);
  (*model)->Vertex(Facing(glm::vec4(0.25f, 0.5f, 0.75f, 1.0f)), varyings.data());
  EXPECT_EQ(varyings,
            (std::vector<double>{0.25, 0.5, 0.75, 1.0, 0.0, 0.0, 1.0, 1.0, 2.0, 3.0, 1.0}));
}

TEST(PointModelTest, AllVaryingsAreSmooth) {
  const auto model = MakePointModel(BaseUniforms());
  ASSERT_TRUE(model);
  EXPECT_EQ((*model)->varyings(),
            std::vector<Interpolation>(kPointVaryingCount, Interpolation::kSmooth));
}

TEST(PointModelTest, PositionIsTheMvpTimesTheVertexPosition) {
  // MVPMatrix (not MVMatrix) translates (1,1,1,1) by (1,2,3) to (2,3,4,1).
  ValueMap uniforms = BaseUniforms();
  uniforms["MVPMatrix"] = Value::Mat4(Translation({1.0, 2.0, 3.0}));
  const auto model = MakePointModel(uniforms);
  ASSERT_TRUE(model);
  std::vector<double> varyings(kPointVaryingCount);
  Vertex vertex = Facing(glm::vec4(1.0f));
  vertex.position = glm::vec4(1.0f);
  EXPECT_EQ((*model)->Vertex(vertex, varyings.data()), glm::dvec4(2.0, 3.0, 4.0, 1.0));
}

TEST(PointModelTest, IsNamedPoint) {
  const auto model = MakePointModel(BaseUniforms());
  ASSERT_TRUE(model);
  EXPECT_EQ((*model)->name(), "point");
}

TEST(PointModelTest, MissingUniformIsAnErrorNamingIt) {
  ValueMap uniforms = BaseUniforms();
  uniforms.erase("QuadraticAttenuation");
  const auto model = MakePointModel(uniforms);
  ASSERT_FALSE(model);
  EXPECT_EQ(model.error().message,
            "reference model 'point' needs uniform 'QuadraticAttenuation' (float)");
}

TEST(PointModelTest, UnknownOptionIsAnErrorListingTheOptions) {
  const auto model = MakePointModel(BaseUniforms(), {{"gate_specular", "true"}});
  ASSERT_FALSE(model);
  EXPECT_EQ(model.error().message,
            "reference model 'point' has no option 'gate_specular' (options: renormalize_normal)");
}

TEST(PointModelTest, OptionValueOtherThanFalseOrTrueIsAnError) {
  const auto model = MakePointModel(BaseUniforms(), {{"renormalize_normal", "1"}});
  ASSERT_FALSE(model);
  EXPECT_EQ(model.error().message,
            "option 'renormalize_normal' of reference model 'point' takes \"false\" or \"true\", "
            "not \"1\"");
}

}  // namespace
}  // namespace shadecheck::reference
