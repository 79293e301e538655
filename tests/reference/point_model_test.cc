
#include <cmath>
#include <cstddef>
#include <memory>
#include <vector>

#include <glm/glm.hpp>
#include <gtest/gtest.h>

#include "tests/support/lecture_models.h"
#include "tests/support/band_check.h"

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

// Widest band, in float ULPs of the value, of a varying or channel of the examples below where no
// comparison is undecided: measured 224 (ULPs of the binade below 0.125, the double value being
// just under it), at the specular (N·H)^2 · 0.5 · 1/2 with H = normalize(L + E) of an L already
// divided by its length; diffuse only, 49 (0.4), attenuated 1/3, 55.
constexpr double kBandUlps = 256;
constexpr testing::BandCheck kBands{kBandUlps};
using testing::Holds;
using testing::ShadeBand;
using testing::UlpsOf;

// The fragment colour of `vertex` shaded with its own varyings (no interpolation); the bands
// are checked to hold it (ShadeBoth).
glm::dvec4 Shade(const ValueMap& uniforms, const Vertex& vertex, const CorrectionSet& corrections = {}) {
  const auto model = MakePointModel(uniforms, corrections);
  EXPECT_TRUE(model) << model.error().message;
  return kBands.ShadeBoth(**model, vertex);
}

// The colour band of `vertex` shaded with its own varying bands.
IntervalVec4 ShadeBand(const ValueMap& uniforms, const Vertex& vertex,
                       const CorrectionSet& corrections = {}) {
  const auto model = MakePointModel(uniforms, corrections);
  EXPECT_TRUE(model) << model.error().message;
  return ShadeBand(**model, vertex);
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
  kBands.FragmentBand(**model, varyings);
}

TEST(PointModelTest, RenormalizeNormalOptionRenormalisesTheInterpolatedNormal) {
  // The varying (0,0,0.8) of the test above renormalised to (0,0,1): diffuse 1.
  const auto model = MakePointModel(BaseUniforms(), {Correction::kRenormalizeNormal});
  ASSERT_TRUE(model) << model.error().message;
  const double varyings[kPointVaryingCount] = {1.0, 1.0, 1.0, 1.0, 0.0, 0.0,
                                               0.8, 0.0, 0.0, 0.0, 1.0};
  EXPECT_EQ((*model)->Fragment(varyings).r, 1.0);
  kBands.FragmentBand(**model, varyings);
}

TEST(PointModelTest, BandOfALitPixelIsAFewUlpsWide) {
  // The specular example: N·H = 1/sqrt(2) squared, times 0.5 and 1/2: 0.125, no diffuse colour.
  ValueMap uniforms = BaseUniforms();
  uniforms["EyeDirection"] = Value::Vec3({0.0, 1.0, 0.0});
  uniforms["Shininess"] = Value::Float(2.0);
  uniforms["Strength"] = Value::Float(0.5);
  uniforms["ConstantAttenuation"] = Value::Float(2.0);
  const IntervalVec4 band = ShadeBand(uniforms, Facing(glm::vec4(0.0f, 0.0f, 0.0f, 1.0f)));
  EXPECT_TRUE(Holds(band.r, 0.125));
  EXPECT_GT(band.r.Width(), 0.0);
  EXPECT_LE(UlpsOf(band.r, 0.125), kBandUlps);
  EXPECT_EQ(band.a.lo(), 1.0);  // alpha passes through exactly
  EXPECT_EQ(band.a.hi(), 1.0);
}

TEST(PointModelTest, GateAtADiffuseOfExactlyZeroIsDecidedAndLeavesExactlyTheAmbient) {
  // The light below the surface's plane, at (2,0,-1): N·L < 0 for every value GLSL allows, so
  // the diffuse is exactly 0 and the gate decided: the specular is not taken, not even its
  // undefined pow(0, 0) (EyeDirection (0,0,-1) puts H below the plane too, Shininess 0).
  // Ambient 0.25 on a white surface, unlit by the light: exactly 0.25.
  ValueMap uniforms = BaseUniforms();
  uniforms["LightPosition"] = Value::Vec3({2.0, 0.0, -1.0});
  uniforms["EyeDirection"] = Value::Vec3({0.0, 0.0, -1.0});
  uniforms["Ambient"] = Value::Vec3({0.25, 0.25, 0.25});
  uniforms["Shininess"] = Value::Float(0.0);
  uniforms["Strength"] = Value::Float(1.0);
  const IntervalVec4 band = ShadeBand(uniforms, Facing(glm::vec4(1.0f)));
  EXPECT_FALSE(testing::AnyUndecided(band));
  for (glm::length_t i = 0; i < 3; ++i) {
    EXPECT_FALSE(band[i].undefined()) << i;
    EXPECT_EQ(band[i].lo(), 0.25) << i;
    EXPECT_EQ(band[i].hi(), 0.25) << i;
  }
  EXPECT_EQ(Shade(uniforms, Facing(glm::vec4(1.0f))).r, 0.25);
}

TEST(PointModelTest, GateAtALightInTheSurfacesPlaneIsUndecided) {
  // NoSpecularWhereTheDiffuseIsZero's light at (2,0,0): the direction's z is 0 / distance, which
  // GLSL's 2.5-ULP division may return as a denormal 2^-148 (unflushed): N·L may be a tiny
  // positive, so the gate may take the specular (N·H = 1/sqrt(2), Strength 1). The band spans
  // both branches and the select counts as undecided.
  ValueMap uniforms = BaseUniforms();
  uniforms["LightPosition"] = Value::Vec3({2.0, 0.0, 0.0});
  uniforms["Strength"] = Value::Float(1.0);
  const IntervalVec4 band = ShadeBand(uniforms, Facing(glm::vec4(0.0f, 0.0f, 0.0f, 1.0f)));
  EXPECT_TRUE(testing::AnyUndecided(band));
  EXPECT_EQ(band.r.lo(), 0.0);
  EXPECT_GT(band.r.hi(), 0.7);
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

}  // namespace
}  // namespace shadecheck::reference
