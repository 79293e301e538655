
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
// (constant 1), its cone pointing straight down with cutoff cosine 0.5 and exponent 1; the eye
// along +z; no ambient; specular off (Strength 0).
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
      {"ConeDirection", Value::Vec3({0.0, 0.0, -1.0})},
      {"SpotCosCutoff", Value::Float(0.5)},
      {"SpotExponent", Value::Float(1.0)},
  };
}

// A vertex at the origin with normal (0,0,1) and colour `color`.
Vertex Facing(glm::vec4 color) {
  return Vertex{glm::vec4(0.0f, 0.0f, 0.0f, 1.0f), glm::vec3(0.0f, 0.0f, 1.0f), color};
}

// Widest band, in float ULPs of the value, of a varying or channel of the examples below where no
// comparison is undecided: measured 104, at 0.64 = 0.8^2 (pow of spotCos = L·(-axis) with L
// divided by its length); exponent 1, 71 (0.8 / 3).
constexpr double kBandUlps = 128;
constexpr testing::BandCheck kBands{kBandUlps};
using testing::Holds;
using testing::ShadeBand;
using testing::UlpsOf;

// The fragment colour of `vertex` shaded with its own varyings (no interpolation); the bands
// are checked to hold it (ShadeBoth).
glm::dvec4 Shade(const ValueMap& uniforms, const Vertex& vertex) {
  const auto model = MakeSpotModel(uniforms);
  EXPECT_TRUE(model) << model.error().message;
  return kBands.ShadeBoth(**model, vertex);
}

// The colour band of `vertex` shaded with its own varying bands.
IntervalVec4 ShadeBand(const ValueMap& uniforms, const Vertex& vertex) {
  const auto model = MakeSpotModel(uniforms);
  EXPECT_TRUE(model) << model.error().message;
  return ShadeBand(**model, vertex);
}

TEST(SpotModelTest, InsideTheConeTheLightIsScaledBySpotCosToTheExponent) {
  // Cone axis (0,-0.6,-0.8), direction from the light (0,0,-1): spotCos = L·(-axis) = 0.8, not
  // below 0.5; exponent 2: attenuation 1 · 0.8^2 = 0.64; N·L = 1 on a white surface: 0.64.
  ValueMap uniforms = BaseUniforms();
  uniforms["ConeDirection"] = Value::Vec3({0.0, -0.6, -0.8});
  uniforms["SpotExponent"] = Value::Float(2.0);
  const glm::dvec4 color = Shade(uniforms, Facing(glm::vec4(1.0f)));
  EXPECT_NEAR(color.r, 0.64, kTolerance);
}

TEST(SpotModelTest, OutsideTheConeOnlyAmbientRemains) {
  // spotCos 0.8 below the cutoff 0.9: attenuation 0 takes diffuse and specular (N·H = 1,
  // Strength 1) away; ambient 0.25 on a white surface remains.
  ValueMap uniforms = BaseUniforms();
  uniforms["ConeDirection"] = Value::Vec3({0.0, -0.6, -0.8});
  uniforms["SpotCosCutoff"] = Value::Float(0.9);
  uniforms["Ambient"] = Value::Vec3({0.25, 0.25, 0.25});
  uniforms["Strength"] = Value::Float(1.0);
  const glm::dvec4 color = Shade(uniforms, Facing(glm::vec4(1.0f)));
  EXPECT_EQ(color.r, 0.25);
}

TEST(SpotModelTest, SpotCosEqualToTheCutoffIsInside) {
  // On the axis spotCos = 1 = SpotCosCutoff, not below it: lit, 1 · 1^1 · N·L = 1.
  ValueMap uniforms = BaseUniforms();
  uniforms["SpotCosCutoff"] = Value::Float(1.0);
  const glm::dvec4 color = Shade(uniforms, Facing(glm::vec4(1.0f)));
  EXPECT_EQ(color.r, 1.0);
}

TEST(SpotModelTest, ConeIsMeasuredAlongTheDirectionFromTheLight) {
  // A cone pointing up, away from the surface: spotCos = (0,0,1)·(0,0,-1) = -1, outside.
  ValueMap uniforms = BaseUniforms();
  uniforms["ConeDirection"] = Value::Vec3({0.0, 0.0, 1.0});
  const glm::dvec4 color = Shade(uniforms, Facing(glm::vec4(1.0f)));
  EXPECT_EQ(color.r, 0.0);
}

TEST(SpotModelTest, ConeScalesTheDistanceAttenuation) {
  // Distance 2 with c = 1, l = 0.5, q = 0.25 gives 1/3; spotCos 0.8 to the exponent 1:
  // 0.8 / 3 = 0.26666666666666666 on a white surface.
  ValueMap uniforms = BaseUniforms();
  uniforms["ConeDirection"] = Value::Vec3({0.0, -0.6, -0.8});
  uniforms["LinearAttenuation"] = Value::Float(0.5);
  uniforms["QuadraticAttenuation"] = Value::Float(0.25);
  const glm::dvec4 color = Shade(uniforms, Facing(glm::vec4(1.0f)));
  EXPECT_NEAR(color.r, 0.8 / 3.0, kTolerance);
}

TEST(SpotModelTest, BandInsideTheConeIsAFewUlpsWide) {
  // The first example, 0.64, well inside the cone: the comparison is decided.
  ValueMap uniforms = BaseUniforms();
  uniforms["ConeDirection"] = Value::Vec3({0.0, -0.6, -0.8});
  uniforms["SpotExponent"] = Value::Float(2.0);
  const IntervalVec4 band = ShadeBand(uniforms, Facing(glm::vec4(1.0f)));
  EXPECT_FALSE(testing::AnyUndecided(band));
  EXPECT_TRUE(Holds(band.r, 0.64));
  EXPECT_GT(band.r.Width(), 0.0);
  EXPECT_LE(UlpsOf(band.r, 0.64), kBandUlps);
}

TEST(SpotModelTest, ConeEdgeAtTheCutoffGivesABandSpanningBothBranches) {
  // SpotCosEqualToTheCutoffIsInside: spotCos is 1 = SpotCosCutoff in exact arithmetic, but GLSL
  // may compute it a few ULPs either side: inside (1) and outside (0) are both allowed.
  ValueMap uniforms = BaseUniforms();
  uniforms["SpotCosCutoff"] = Value::Float(1.0);
  const IntervalVec4 band = ShadeBand(uniforms, Facing(glm::vec4(1.0f)));
  EXPECT_TRUE(testing::AnyUndecided(band));
  EXPECT_FALSE(band.r.undefined());
  EXPECT_LE(band.r.lo(), 0.0);
  EXPECT_GE(band.r.hi(), 1.0);
}

TEST(SpotModelTest, OutsideTheConeTheBandIsExactlyTheAmbient) {
  // OutsideTheConeOnlyAmbientRemains: spotCos 0.8 is below 0.9 for every value GLSL allows, so
  // the cone is decided and the band is the ambient 0.25 exactly.
  ValueMap uniforms = BaseUniforms();
  uniforms["ConeDirection"] = Value::Vec3({0.0, -0.6, -0.8});
  uniforms["SpotCosCutoff"] = Value::Float(0.9);
  uniforms["Ambient"] = Value::Vec3({0.25, 0.25, 0.25});
  uniforms["Strength"] = Value::Float(1.0);
  const IntervalVec4 band = ShadeBand(uniforms, Facing(glm::vec4(1.0f)));
  EXPECT_FALSE(testing::AnyUndecided(band));
  EXPECT_EQ(band.r.lo(), 0.25);
  EXPECT_EQ(band.r.hi(), 0.25);
}

TEST(SpotModelTest, DecidedOutsideKeepsAnUndefinedPowOut) {
  // ConeIsMeasuredAlongTheDirectionFromTheLight with cutoff 0 and exponent 0: spotCos = -1 is
  // outside for every value GLSL allows, and the lit branch's pow (of -1 or 0, to the 0th) is
  // undefined, but the shader never evaluates it outside the cone: the band is exactly 0.
  ValueMap uniforms = BaseUniforms();
  uniforms["ConeDirection"] = Value::Vec3({0.0, 0.0, 1.0});
  uniforms["SpotCosCutoff"] = Value::Float(0.0);
  uniforms["SpotExponent"] = Value::Float(0.0);
  const IntervalVec4 band = ShadeBand(uniforms, Facing(glm::vec4(1.0f)));
  EXPECT_FALSE(band.r.undefined());
  EXPECT_EQ(band.r.lo(), 0.0);
  EXPECT_EQ(band.r.hi(), 0.0);
}

TEST(SpotModelTest, InterpolatedNormalIsNotRenormalised) {
  // Normal varying (0,0,0.8), L = (0,0,1) on the cone's axis: diffuse 0.8.
  const auto model = MakeSpotModel(BaseUniforms());
  ASSERT_TRUE(model);
  const double varyings[kSpotVaryingCount] = {1.0, 1.0, 1.0, 1.0, 0.0, 0.0,
                                              0.8, 0.0, 0.0, 0.0, 1.0};
  EXPECT_EQ((*model)->Fragment(varyings).r, 0.8);
  kBands.FragmentBand(**model, varyings);
}

TEST(SpotModelTest, RenormalizeNormalOptionRenormalisesTheInterpolatedNormal) {
  // The varying (0,0,0.8) of the test above renormalised to (0,0,1): diffuse 1.
  const auto model = MakeSpotModel(BaseUniforms(), {Correction::kRenormalizeNormal});
  ASSERT_TRUE(model) << model.error().message;
  const double varyings[kSpotVaryingCount] = {1.0, 1.0, 1.0, 1.0, 0.0, 0.0,
                                              0.8, 0.0, 0.0, 0.0, 1.0};
  EXPECT_EQ((*model)->Fragment(varyings).r, 1.0);
  kBands.FragmentBand(**model, varyings);
}

TEST(SpotModelTest, AllVaryingsAreSmooth) {
  const auto model = MakeSpotModel(BaseUniforms());
  ASSERT_TRUE(model);
  EXPECT_EQ((*model)->varyings(),
            std::vector<Interpolation>(kSpotVaryingCount, Interpolation::kSmooth));
}

TEST(SpotModelTest, IsNamedSpot) {
  const auto model = MakeSpotModel(BaseUniforms());
  ASSERT_TRUE(model);
  EXPECT_EQ((*model)->name(), "spot");
}

TEST(SpotModelTest, MissingConeUniformIsAnErrorNamingIt) {
  ValueMap uniforms = BaseUniforms();
  uniforms.erase("SpotCosCutoff");
  const auto model = MakeSpotModel(uniforms);
  ASSERT_FALSE(model);
  EXPECT_EQ(model.error().message, "reference model 'spot' needs uniform 'SpotCosCutoff' (float)");
}

}  // namespace
}  // namespace shadecheck::reference
