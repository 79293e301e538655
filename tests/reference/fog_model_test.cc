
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

// The surface colour of the tests.
constexpr glm::vec4 kColor(1.0f, 0.5f, 0.0f, 1.0f);

// VP the identity (ptloc = vPos), fog on, a grey fog of alpha 0.
ValueMap BaseUniforms() {
  return {
      {"VP", Value::Mat4(glm::dmat4(1.0))},
      {"enable_fog", Value::Int(1)},
      {"fog_color", Value::Vec4({0.5, 0.5, 0.5, 0.0})},
  };
}

// A translation by `t`.
glm::dmat4 Translation(const glm::dvec3& t) {
  glm::dmat4 m(1.0);
  m[3] = glm::dvec4(t, 1.0);
  return m;
}

// A vertex of colour kColor at `position` (w = 1).
Vertex At(glm::vec3 position) { return Vertex{glm::vec4(position, 1.0f), glm::vec3(0.0f), kColor}; }

// Widest band, in float ULPs of the value, of a varying or channel of the examples below: measured
// 25 (0.929, eye-space fog: the length's sqrt on top of the two exponentials' 3.5 + 2|x| ULPs);
// clip-space full density 18.
constexpr double kBandUlps = 32;
constexpr testing::BandCheck kBands{kBandUlps};
using testing::Holds;
using testing::ShadeBand;
using testing::UlpsOf;

// The fragment colour of `vertex` shaded with its own varyings (no interpolation); the bands
// are checked to hold it (ShadeBoth).
glm::dvec4 Shade(const ValueMap& uniforms, const Vertex& vertex, const CorrectionSet& corrections = {}) {
  const auto model = MakeFogModel(uniforms, corrections);
  EXPECT_TRUE(model) << model.error().message;
  return kBands.ShadeBoth(**model, vertex);
}

// The colour band of `vertex` shaded with its own varying bands.
IntervalVec4 ShadeBand(const ValueMap& uniforms, const Vertex& vertex,
                       const CorrectionSet& corrections = {}) {
  const auto model = MakeFogModel(uniforms, corrections);
  EXPECT_TRUE(model) << model.error().message;
  return ShadeBand(**model, vertex);
}

// At ptloc (0, -5, ±1/64) both densities are full (de = 25 · smoothstep(0, 6, 6) = 25,
// di = 45 · smoothstep(0, 4, 7) = 45), so the red channel is 1 · e^-(25/64) + 0.5 ·
// (1 - e^-(45/64)) = 0.676633846161729 + 0.5 · 0.5049641030738015. (1/64 is exact in float.)
constexpr float kNearDepth = 1.0f / 64.0f;
constexpr double kFullDensityRed = 0.9291158976986297;

TEST(FogModelTest, FogExtinguishesAndInScattersTheColour) {
  EXPECT_NEAR(Shade(BaseUniforms(), At({0.0f, -5.0f, kNearDepth})).r, kFullDensityRed, kTolerance);
}

TEST(FogModelTest, DistanceIsTheMagnitudeOfClipZ) {
  // length(ptloc.z) of z = -1/64 is 1/64: the same fog as above.
  EXPECT_NEAR(Shade(BaseUniforms(), At({0.0f, -5.0f, -kNearDepth})).r, kFullDensityRed, kTolerance);
}

TEST(FogModelTest, HeightIsClipY) {
  // ptloc.y = 2 is above both layers (smoothstep(0, 6, -1) = smoothstep(0, 4, 0) = 0): no fog at
  // any distance.
  EXPECT_EQ(Shade(BaseUniforms(), At({0.0f, 2.0f, 0.5f})), glm::dvec4(kColor));
}

TEST(FogModelTest, AlphaIsFoggedToo) {
  // Alpha 1 · e^-(25/64) + fog alpha 0 · (1 - e^-(45/64)) = 0.676633846161729.
  EXPECT_NEAR(Shade(BaseUniforms(), At({0.0f, -5.0f, kNearDepth})).a, 0.676633846161729,
              kTolerance);
}

TEST(FogModelTest, FarAwayTheColourIsTheFogColour) {
  // Distance 10 at full density: extinction e^-250 leaves 1e-109 of the colour, in-scattering
  // 1 - e^-450 rounds to 1: rgb = 0.5 exactly.
  const glm::dvec4 color = Shade(BaseUniforms(), At({0.0f, -5.0f, 10.0f}));
  EXPECT_EQ(color.r, 0.5);
  EXPECT_EQ(color.g, 0.5);
  EXPECT_EQ(color.b, 0.5);
}

TEST(FogModelTest, EnableFogZeroLeavesTheColourUnchanged) {
  ValueMap uniforms = BaseUniforms();
  uniforms["enable_fog"] = Value::Int(0);
  EXPECT_EQ(Shade(uniforms, At({0.0f, -5.0f, kNearDepth})), glm::dvec4(kColor));
}

TEST(FogModelTest, EnableFogOtherThanOneLeavesTheColourUnchanged) {
  // The shader tests enable_fog == 1, so 2 is off too.
  ValueMap uniforms = BaseUniforms();
  uniforms["enable_fog"] = Value::Int(2);
  EXPECT_EQ(Shade(uniforms, At({0.0f, -5.0f, kNearDepth})), glm::dvec4(kColor));
}

TEST(FogModelTest, BandOfAFoggedPixelIsAFewUlpsWide) {
  // The full-density example: exp's (3 + 2|x|)-ULP allowance (llvmpipe's exp2 plus its argument
  // reduction) on both exponentials, then the sum.
  const IntervalVec4 band = ShadeBand(BaseUniforms(), At({0.0f, -5.0f, kNearDepth}));
  EXPECT_TRUE(Holds(band.r, kFullDensityRed));
  EXPECT_GT(band.r.Width(), 0.0);
  EXPECT_LE(UlpsOf(band.r, kFullDensityRed), kBandUlps);
}

TEST(FogModelTest, BandWithFogOffIsTheColourExactly) {
  ValueMap uniforms = BaseUniforms();
  uniforms["enable_fog"] = Value::Int(0);
  const IntervalVec4 band = ShadeBand(uniforms, At({0.0f, -5.0f, kNearDepth}));
  for (glm::length_t i = 0; i < 4; ++i) {
    EXPECT_EQ(band[i].lo(), kColor[i]) << i;
    EXPECT_EQ(band[i].hi(), kColor[i]) << i;
  }
}

TEST(FogModelTest, VaryingsAreColourThenPtloc) {
  // VP translates the origin to ptloc (1,2,3,1).
  ValueMap uniforms = BaseUniforms();
  uniforms["VP"] = Value::Mat4(Translation({1.0, 2.0, 3.0}));
  const auto model = MakeFogModel(uniforms);
  ASSERT_TRUE(model);
  std::vector<double> varyings(kFogVaryingCount);
  (*model)->Vertex(At({0.0f, 0.0f, 0.0f}), varyings.data());
  EXPECT_EQ(varyings, (std::vector<double>{1.0, 0.5, 0.0, 1.0, 1.0, 2.0, 3.0, 1.0}));
}

TEST(FogModelTest, PositionIsPtloc) {
  ValueMap uniforms = BaseUniforms();
  uniforms["VP"] = Value::Mat4(Translation({1.0, 2.0, 3.0}));
  const auto model = MakeFogModel(uniforms);
  ASSERT_TRUE(model);
  std::vector<double> varyings(kFogVaryingCount);
  EXPECT_EQ((*model)->Vertex(At({1.0f, 1.0f, 1.0f}), varyings.data()),
            glm::dvec4(2.0, 3.0, 4.0, 1.0));
}

TEST(FogModelTest, AllVaryingsAreSmooth) {
  const auto model = MakeFogModel(BaseUniforms());
  ASSERT_TRUE(model);
  EXPECT_EQ((*model)->varyings(),
            std::vector<Interpolation>(kFogVaryingCount, Interpolation::kSmooth));
}

// The uniforms M and MV (shaders/fixed/fog.vert's) of a camera 1/64 in front of a point lowered to
// world height -5: model translates by (0,-5,0), view by (0,5,-1/64), model-view by (0,0,-1/64).
ValueMap EyeSpaceUniforms() {
  ValueMap uniforms = BaseUniforms();
  uniforms["M"] = Value::Mat4(Translation({0.0, -5.0, 0.0}));
  uniforms["MV"] = Value::Mat4(Translation({0.0, 0.0, -kNearDepth}));
  return uniforms;
}

TEST(FogModelTest, EyeSpaceVaryingsAreColourEyePositionThenWorldHeight) {
  const auto model = MakeFogModel(EyeSpaceUniforms(), {Correction::kFogSpaceEye});
  ASSERT_TRUE(model) << model.error().message;
  std::vector<double> varyings(kFogVaryingCount);
  (*model)->Vertex(At({0.0f, 0.0f, 0.0f}), varyings.data());
  EXPECT_EQ(varyings, (std::vector<double>{1.0, 0.5, 0.0, 1.0, 0.0, 0.0, -1.0 / 64.0, -5.0}));
}

TEST(FogModelTest, EyeSpaceOptionTakesDistanceFromTheEyeAndHeightFromTheWorld) {
  // ptloc = (0,0,0,1) would give no fog (z = 0); eye distance 1/64 and world height -5 give
  // the full-density fog.
  const glm::dvec4 color =
      Shade(EyeSpaceUniforms(), At({0.0f, 0.0f, 0.0f}), {Correction::kFogSpaceEye});
  EXPECT_NEAR(color.r, kFullDensityRed, kTolerance);
}

TEST(FogModelTest, ClipSpaceIgnoresTheSceneTransforms) {
  // The same vertex as above without the option: ptloc.z = 0, no fog.
  EXPECT_EQ(Shade(EyeSpaceUniforms(), At({0.0f, 0.0f, 0.0f})), glm::dvec4(kColor));
}

TEST(FogModelTest, EyeSpaceOptionNeedsTheModelViewAndModelUniforms) {
  const auto model = MakeFogModel(BaseUniforms(), {Correction::kFogSpaceEye});
  ASSERT_FALSE(model);
  EXPECT_EQ(model.error().message, "reference model 'fog' needs uniform 'MV' (mat4)");
}

TEST(FogModelTest, ClipSpaceNeedsNoSceneQuantity) {
  // BaseUniforms has no M or MV.
  const auto model = MakeFogModel(BaseUniforms(), {});
  EXPECT_TRUE(model) << model.error().message;
}

TEST(FogModelTest, IsNamedFog) {
  const auto model = MakeFogModel(BaseUniforms());
  ASSERT_TRUE(model);
  EXPECT_EQ((*model)->name(), "fog");
}

TEST(FogModelTest, EnableFogOfTheWrongTypeIsAnErrorNamingIt) {
  // fog.frag declares `uniform int enable_fog`.
  ValueMap uniforms = BaseUniforms();
  uniforms["enable_fog"] = Value::Float(1.0);
  const auto model = MakeFogModel(uniforms);
  ASSERT_FALSE(model);
  EXPECT_EQ(model.error().message, "reference model 'fog' needs uniform 'enable_fog' (int)");
}

TEST(FogModelTest, MissingUniformIsAnErrorNamingIt) {
  ValueMap uniforms = BaseUniforms();
  uniforms.erase("fog_color");
  const auto model = MakeFogModel(uniforms);
  ASSERT_FALSE(model);
  EXPECT_EQ(model.error().message, "reference model 'fog' needs uniform 'fog_color' (vec4)");
}

}  // namespace
}  // namespace shadecheck::reference
