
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

constexpr int kAttenuationVarying = 13;  // after colour, normal, light direction, half vector

// Identity transforms; a white light at (0,0,2), straight above the origin, unattenuated
// (constant 1); the eye along +z; no ambient; specular off (Strength 0).
ValueMap BaseUniforms() {
  return {
      {"MVPMatrix", Value::Mat4(glm::dmat4(1.0))},
      {"NormalMatrix", Value::Mat3(glm::dmat3(1.0))},
      {"LightPosition", Value::Vec3({0.0, 0.0, 2.0})},
      {"EyeDirection", Value::Vec3({0.0, 0.0, 1.0})},
      {"ConstantAttenuation", Value::Float(1.0)},
      {"LinearAttenuation", Value::Float(0.0)},
      {"QuadraticAttenuation", Value::Float(0.0)},
      {"Ambient", Value::Vec3({0.0, 0.0, 0.0})},
      {"LightColor", Value::Vec3({1.0, 1.0, 1.0})},
      {"Shininess", Value::Float(1.0)},
      {"Strength", Value::Float(0.0)},
  };
}

// A translation by `t`.
glm::dmat4 Translation(const glm::dvec3& t) {
  glm::dmat4 m(1.0);
  m[3] = glm::dvec4(t, 1.0);
  return m;
}

// A vertex at `position` (w = 1) with normal (0,0,1) and colour `color`.
Vertex Facing(glm::vec4 color, glm::vec3 position = glm::vec3(0.0f)) {
  return Vertex{glm::vec4(position, 1.0f), glm::vec3(0.0f, 0.0f, 1.0f), color};
}

// Widest band, in float ULPs of the value, of a varying or channel of the examples below: measured
// 78, the lit pixel of BandOfALitPixelIsAFewUlpsWide (diffuse and a squared specular, both times
// the attenuation); the vertex stage's varyings, 35 at most (the half vector).
constexpr double kBandUlps = 96;
constexpr testing::BandCheck kBands{kBandUlps, false};
using testing::Holds;
using testing::ShadeBand;
using testing::UlpsOf;

// The varyings the vertex stage writes for `vertex`; the interval stage's bands are checked to
// hold them.
std::vector<double> VaryingsOf(const ValueMap& uniforms, const Vertex& vertex,
                               const CorrectionSet& corrections = {}) {
  const auto model = MakePointVertexModel(uniforms, corrections);
  EXPECT_TRUE(model) << model.error().message;
  std::vector<double> varyings(kPointVertexVaryingCount);
  std::vector<Interval> bands(kPointVertexVaryingCount);
  (*model)->Vertex(vertex, varyings.data());
  (*model)->VertexBand(vertex, bands.data());
  kBands.ExpectHold(bands.data(), varyings.data(), kPointVertexVaryingCount, false);
  return varyings;
}

// The varyings of a white fragment: colour 1, then `normal`, `light_direction`, `half_vector`
// and `attenuation`.
std::vector<double> FragmentVaryings(const glm::dvec3& normal, const glm::dvec3& light_direction,
                                     const glm::dvec3& half_vector, double attenuation) {
  return {1.0,
          1.0,
          1.0,
          1.0,
          normal.x,
          normal.y,
          normal.z,
          light_direction.x,
          light_direction.y,
          light_direction.z,
          half_vector.x,
          half_vector.y,
          half_vector.z,
          attenuation};
}

TEST(PointVertexModelTest, VaryingsAreColourNormalLightDirectionHalfVectorThenAttenuation) {
  // Light 2 above the origin: LightDirection (0,0,2)/2 = (0,0,1), HalfVector
  // normalize((0,0,1) + (0,0,1)) = (0,0,1); c = 1, l = 0.5, q = 0.25: 1 / (1 + 1 + 1) = 1/3.
  ValueMap uniforms = BaseUniforms();
  uniforms["LinearAttenuation"] = Value::Float(0.5);
  uniforms["QuadraticAttenuation"] = Value::Float(0.25);
  EXPECT_EQ(VaryingsOf(uniforms, Facing(glm::vec4(0.25f, 0.5f, 0.75f, 1.0f))),
            (std::vector<double>{0.25, 0.5, 0.75, 1.0, 0.0, 0.0, 1.0, 0.0, 0.0, 1.0, 0.0, 0.0, 1.0,
                                 1.0 / 3.0}));
}

TEST(PointVertexModelTest, AllVaryingsAreSmooth) {
  const auto model = MakePointVertexModel(BaseUniforms());
  ASSERT_TRUE(model);
  EXPECT_EQ((*model)->varyings(),
            std::vector<Interpolation>(kPointVertexVaryingCount, Interpolation::kSmooth));
}

TEST(PointVertexModelTest, FragmentAttenuatesTheDiffuse) {
  // N·L = 1, attenuation 0.5: a white surface gets 1 · (0 + 1 · 1 · 0.5) = 0.5.
  const auto model = MakePointVertexModel(BaseUniforms());
  ASSERT_TRUE(model);
  const std::vector<double> varyings = FragmentVaryings({0, 0, 1}, {0, 0, 1}, {0, 0, 1}, 0.5);
  EXPECT_EQ((*model)->Fragment(varyings.data()).r, 0.5);
  kBands.FragmentBand(**model, varyings.data());
}

TEST(PointVertexModelTest, FragmentAttenuatesTheSpecular) {
  // Black surface, N·L = 1, N·H = 0.8, Shininess 2, Strength 0.5, attenuation 0.5:
  // 0.8^2 · 0.5 · 0.5 = 0.16.
  ValueMap uniforms = BaseUniforms();
  uniforms["Shininess"] = Value::Float(2.0);
  uniforms["Strength"] = Value::Float(0.5);
  const auto model = MakePointVertexModel(uniforms);
  ASSERT_TRUE(model);
  std::vector<double> varyings = FragmentVaryings({0, 0, 1}, {0, 0, 1}, {0, 0.6, 0.8}, 0.5);
  varyings[0] = varyings[1] = varyings[2] = 0.0;
  EXPECT_NEAR((*model)->Fragment(varyings.data()).r, 0.16, 1e-15);
  kBands.FragmentBand(**model, varyings.data());
}

TEST(PointVertexModelTest, NoSpecularWhereTheDiffuseIsZero) {
  // LightDirection (1,0,0) in the surface's plane: N·L = 0; N·H = 0.8 with Strength 1 would add
  // 0.8 to the black surface, the gate keeps it 0.
  ValueMap uniforms = BaseUniforms();
  uniforms["Strength"] = Value::Float(1.0);
  const auto model = MakePointVertexModel(uniforms);
  ASSERT_TRUE(model);
  std::vector<double> varyings = FragmentVaryings({0, 0, 1}, {1, 0, 0}, {0, 0.6, 0.8}, 1.0);
  varyings[0] = varyings[1] = varyings[2] = 0.0;
  EXPECT_EQ((*model)->Fragment(varyings.data()).r, 0.0);
  kBands.FragmentBand(**model, varyings.data());
}

TEST(PointVertexModelTest, BandOfALitPixelIsAFewUlpsWide) {
  // Light at (0,1.2,1.6), distance 2: L = (0,0.6,0.8), H = normalize(L + (0,0,1)) =
  // (0,1,3)/sqrt(10), attenuation 1/3 (c = 1, l = 0.5, q = 0.25); N·L = 0.8, N·H = 3/sqrt(10),
  // Shininess 2, Strength 0.5 on a 0.5 grey: (0.5 · 0.8 + 0.9 · 0.5) / 3 = 0.28333333333333333.
  ValueMap uniforms = BaseUniforms();
  uniforms["LightPosition"] = Value::Vec3({0.0, 1.2, 1.6});
  uniforms["LinearAttenuation"] = Value::Float(0.5);
  uniforms["QuadraticAttenuation"] = Value::Float(0.25);
  uniforms["Shininess"] = Value::Float(2.0);
  uniforms["Strength"] = Value::Float(0.5);
  const auto model = MakePointVertexModel(uniforms);
  ASSERT_TRUE(model);
  const IntervalVec4 band = ShadeBand(**model, Facing(glm::vec4(0.5f)));
  EXPECT_TRUE(Holds(band.r, 0.28333333333333333));
  EXPECT_GT(band.r.Width(), 0.0);
  EXPECT_LE(UlpsOf(band.r, 0.28333333333333333), kBandUlps);
}

TEST(PointVertexModelTest, GateAtAnInterpolatedDiffuseOfExactlyZeroIsDecided) {
  // NoSpecularWhereTheDiffuseIsZero's varyings: N = (0,0,1), L = (1,0,0) give N·L = 0 exactly
  // (products of floats with 0), so the gate is decided and the band is exactly 0.
  ValueMap uniforms = BaseUniforms();
  uniforms["Strength"] = Value::Float(1.0);
  const auto model = MakePointVertexModel(uniforms);
  ASSERT_TRUE(model);
  std::vector<double> varyings = FragmentVaryings({0, 0, 1}, {1, 0, 0}, {0, 0.6, 0.8}, 1.0);
  varyings[0] = varyings[1] = varyings[2] = 0.0;
  const IntervalVec4 band = kBands.FragmentBand(**model, varyings.data());
  EXPECT_FALSE(testing::AnyUndecided(band));
  EXPECT_EQ(band.r.lo(), 0.0);
  EXPECT_EQ(band.r.hi(), 0.0);
}

TEST(PointVertexModelTest, InterpolatedLightDirectionIsNotRenormalised) {
  // Halfway between light directions (0.6,0,0.8) and (-0.6,0,0.8) the varying is (0,0,0.8):
  // diffuse 0.8 (renormalising would give 1).
  const auto model = MakePointVertexModel(BaseUniforms());
  ASSERT_TRUE(model);
  const std::vector<double> varyings = FragmentVaryings({0, 0, 1}, {0, 0, 0.8}, {0, 0, 1}, 1.0);
  EXPECT_EQ((*model)->Fragment(varyings.data()).r, 0.8);
  kBands.FragmentBand(**model, varyings.data());
}

TEST(PointVertexModelTest, LightVectorIsFromTheObjectSpacePosition) {
  // The shader subtracts the object-space (0,0,1) from LightPosition (0,0,2), whatever the
  // model-view: distance 1, and with c = 0, l = 1 attenuation 1.
  ValueMap uniforms = BaseUniforms();
  uniforms["ConstantAttenuation"] = Value::Float(0.0);
  uniforms["LinearAttenuation"] = Value::Float(1.0);
  uniforms["MVMatrix"] = Value::Mat4(Translation({0.0, 0.0, -1.0}));
  const std::vector<double> varyings =
      VaryingsOf(uniforms, Facing(glm::vec4(1.0f), glm::vec3(0.0f, 0.0f, 1.0f)));
  EXPECT_EQ(varyings[kAttenuationVarying], 1.0);
}

TEST(PointVertexModelTest, EyePositionOptionTakesTheLightVectorFromTheEyeSpacePosition) {
  // MVMatrix moves (0,0,1) to the eye-space origin, 2 from the light: attenuation 1/2.
  ValueMap uniforms = BaseUniforms();
  uniforms["ConstantAttenuation"] = Value::Float(0.0);
  uniforms["LinearAttenuation"] = Value::Float(1.0);
  uniforms["MVMatrix"] = Value::Mat4(Translation({0.0, 0.0, -1.0}));
  const std::vector<double> varyings =
      VaryingsOf(uniforms, Facing(glm::vec4(1.0f), glm::vec3(0.0f, 0.0f, 1.0f)),
                 {Correction::kLightVectorFromEye});
  EXPECT_EQ(varyings[kAttenuationVarying], 0.5);
}

TEST(PointVertexModelTest, EyePositionOptionNeedsTheModelViewUniform) {
  const auto model = MakePointVertexModel(BaseUniforms(), {Correction::kLightVectorFromEye});
  ASSERT_FALSE(model);
  EXPECT_EQ(model.error().message,
            "reference model 'point_vertex' needs uniform 'MVMatrix' (mat4)");
}

TEST(PointVertexModelTest, ObjectPositionNeedsNoSceneQuantity) {
  // BaseUniforms has no MVMatrix.
  const auto model =
      MakePointVertexModel(BaseUniforms(), {});
  EXPECT_TRUE(model) << model.error().message;
}

TEST(PointVertexModelTest, PositionIsTheMvpTimesTheVertexPosition) {
  // A translation by (1,2,3) moves (1,1,1,1) to (2,3,4,1).
  ValueMap uniforms = BaseUniforms();
  uniforms["MVPMatrix"] = Value::Mat4(Translation({1.0, 2.0, 3.0}));
  const auto model = MakePointVertexModel(uniforms);
  ASSERT_TRUE(model);
  std::vector<double> varyings(kPointVertexVaryingCount);
  EXPECT_EQ((*model)->Vertex(Facing(glm::vec4(1.0f), glm::vec3(1.0f)), varyings.data()),
            glm::dvec4(2.0, 3.0, 4.0, 1.0));
}

TEST(PointVertexModelTest, IsNamedPointVertex) {
  const auto model = MakePointVertexModel(BaseUniforms());
  ASSERT_TRUE(model);
  EXPECT_EQ((*model)->name(), "point_vertex");
}

TEST(PointVertexModelTest, MissingUniformIsAnErrorNamingIt) {
  ValueMap uniforms = BaseUniforms();
  uniforms.erase("EyeDirection");
  const auto model = MakePointVertexModel(uniforms);
  ASSERT_FALSE(model);
  EXPECT_EQ(model.error().message,
            "reference model 'point_vertex' needs uniform 'EyeDirection' (vec3)");
}

}  // namespace
}  // namespace shadecheck::reference
