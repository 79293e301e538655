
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

// Widest band, in float ULPs of the value, of a varying or channel of the examples below where no
// comparison is undecided: measured 60, at 0.32 = 0.8^2 · 0.5 (pow's exp2(y · log2 x) with log2's
// absolute 2^-21 and exp2's 3.5 + 2|x| ULPs, on an N·H carrying the vertex normalize's 12 ULPs);
// diffuse only, 23 (0.4).
constexpr double kBandUlps = 64;
constexpr testing::BandCheck kBands{kBandUlps};
using testing::Holds;
using testing::ShadeBand;
using testing::UlpsOf;

// The fragment colour of `vertex` shaded with its own varyings (no interpolation); the bands
// are checked to hold it (ShadeBoth).
glm::dvec4 Shade(const ValueMap& uniforms, const Vertex& vertex, const CorrectionSet& corrections = {}) {
  const auto model = MakeDirectionalModel(uniforms, corrections);
  EXPECT_TRUE(model) << model.error().message;
  return kBands.ShadeBoth(**model, vertex);
}

// The colour band of `vertex` shaded with its own varying bands.
IntervalVec4 ShadeBand(const ValueMap& uniforms, const Vertex& vertex,
                       const CorrectionSet& corrections = {}) {
  const auto model = MakeDirectionalModel(uniforms, corrections);
  EXPECT_TRUE(model) << model.error().message;
  return ShadeBand(**model, vertex);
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
  kBands.FragmentBand(**model, varyings);
}

TEST(DirectionalModelTest, RenormalizeNormalOptionRenormalisesTheInterpolatedNormal) {
  // The varying (0,0,0.8) of the test above renormalised to (0,0,1): diffuse 1.
  const auto model = MakeDirectionalModel(BaseUniforms(), {Correction::kRenormalizeNormal});
  ASSERT_TRUE(model) << model.error().message;
  const double varyings[kDirectionalVaryingCount] = {1.0, 1.0, 1.0, 1.0, 0.0, 0.0, 0.8};
  EXPECT_EQ((*model)->Fragment(varyings).r, 1.0);
  kBands.FragmentBand(**model, varyings);
}

TEST(DirectionalModelTest, GateSpecularOptionDropsTheSpecularWhereTheDiffuseIsZero) {
  // The back-lit surface above: diffuse 0, so the gated specular is 0 instead of 0.8.
  ValueMap uniforms = BaseUniforms();
  uniforms["LightDirection"] = Value::Vec3({0.0, 0.0, -1.0});
  uniforms["HalfVector"] = Value::Vec3({0.0, 0.6, 0.8});
  uniforms["Strength"] = Value::Float(1.0);
  const glm::dvec4 color =
      Shade(uniforms, Facing(glm::vec4(0.5f, 0.5f, 0.5f, 1.0f)), {Correction::kGateSpecular});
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
      Shade(uniforms, Facing(glm::vec4(0.0f, 0.0f, 0.0f, 1.0f)), {Correction::kGateSpecular});
  EXPECT_NEAR(color.r, 0.32, kTolerance);
}

TEST(DirectionalModelTest, BandOfALitPixelIsAFewUlpsWide) {
  // The diffuse example: N·L = 0.8, rgb 0.4; the band is the floats GLSL allows around it.
  ValueMap uniforms = BaseUniforms();
  uniforms["LightDirection"] = Value::Vec3({0.0, 0.6, 0.8});
  const IntervalVec4 band = ShadeBand(uniforms, Facing(glm::vec4(0.5f, 0.5f, 0.5f, 1.0f)));
  EXPECT_TRUE(Holds(band.r, 0.4));
  EXPECT_GT(band.r.Width(), 0.0);
  EXPECT_LE(UlpsOf(band.r, 0.4), kBandUlps);
  EXPECT_EQ(band.a.lo(), 1.0);  // alpha passes through exactly
  EXPECT_EQ(band.a.hi(), 1.0);
}

TEST(DirectionalModelTest, ShininessZeroOnABackLitNormalGivesAnUndefinedBand) {
  // N·H = -1 clamps to 0 and pow(0, 0) is undefined in GLSL (std::pow gives 1): the specular,
  // and with it every lit channel, is undefined; alpha is not.
  ValueMap uniforms = BaseUniforms();
  uniforms["HalfVector"] = Value::Vec3({0.0, 0.0, -1.0});
  uniforms["Shininess"] = Value::Float(0.0);
  uniforms["Strength"] = Value::Float(1.0);
  const IntervalVec4 band = ShadeBand(uniforms, Facing(glm::vec4(0.5f, 0.5f, 0.5f, 1.0f)));
  EXPECT_TRUE(band.r.undefined());
  EXPECT_TRUE(band.g.undefined());
  EXPECT_TRUE(band.b.undefined());
  EXPECT_FALSE(band.a.undefined());
}

TEST(DirectionalModelTest, GatedSpecularKeepsAnUndefinedPowOutOfADecidedBand) {
  // Back-lit (N·L = -1, diffuse exactly 0) with N·H = -1 and Shininess 0: the gate decides
  // diffuse == 0, so the undefined pow(0, 0) is not taken; ambient 0.25 on a 0.5 surface.
  ValueMap uniforms = BaseUniforms();
  uniforms["LightDirection"] = Value::Vec3({0.0, 0.0, -1.0});
  uniforms["HalfVector"] = Value::Vec3({0.0, 0.0, -1.0});
  uniforms["Ambient"] = Value::Vec3({0.25, 0.25, 0.25});
  uniforms["Shininess"] = Value::Float(0.0);
  uniforms["Strength"] = Value::Float(1.0);
  const IntervalVec4 band =
      ShadeBand(uniforms, Facing(glm::vec4(0.5f, 0.5f, 0.5f, 1.0f)), {Correction::kGateSpecular});
  EXPECT_FALSE(testing::AnyUndecided(band));
  EXPECT_FALSE(band.r.undefined());
  EXPECT_EQ(band.r.lo(), 0.125);
  EXPECT_EQ(band.r.hi(), 0.125);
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

TEST(DirectionalModelTest, FragmentOnlyRenormalisationPassesTheTransformedNormalUnnormalised) {
  // Defect 3's other fix: NormalMatrix 2·I leaves the vertex stage's normal (0,0,2) as it is, and
  // the fragment stage normalises it: diffuse 1 from (0,0,2), and from the varying (0,0,0.8).
  ValueMap uniforms = BaseUniforms();
  uniforms["NormalMatrix"] = Value::Mat3(glm::dmat3(2.0));
  const auto model = MakeDirectionalModel(uniforms, {Correction::kNormalizeFragmentOnly});
  ASSERT_TRUE(model) << model.error().message;
  std::vector<double> varyings(kDirectionalVaryingCount);
  (*model)->Vertex(Facing(glm::vec4(0.25f, 0.5f, 0.75f, 1.0f)), varyings.data());
  EXPECT_EQ(varyings, (std::vector<double>{0.25, 0.5, 0.75, 1.0, 0.0, 0.0, 2.0}));
  const double interpolated[kDirectionalVaryingCount] = {1.0, 1.0, 1.0, 1.0, 0.0, 0.0, 0.8};
  EXPECT_EQ((*model)->Fragment(interpolated).r, 1.0);
  kBands.FragmentBand(**model, interpolated);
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
