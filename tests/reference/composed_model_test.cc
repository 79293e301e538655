// The composed model (reference/composed_model.h) on each of the lecture's formulas, one
// section per formula: what each term computes, its bands, its varyings, its corrections and the
// errors naming a missing or mistyped uniform.
#include <cmath>
#include <cstddef>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>
#include <gtest/gtest.h>

#include "tests/support/band_check.h"
#include "tests/support/lecture_models.h"
#include "tests/support/superbible_examples.h"

namespace shadecheck::reference {
namespace {

// What several formulas' sections share.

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

// A lecture model's factory (tests/support/lecture_models.h).
using ModelFactory = Result<std::unique_ptr<ShaderModel>> (*)(const ValueMap&, const CorrectionSet&);

// The fragment colour of `vertex` shaded by `make`'s model with its own varyings (no
// interpolation); `bands` are checked to hold it (ShadeBoth).
glm::dvec4 ShadeWith(ModelFactory make, const testing::BandCheck& bands, const ValueMap& uniforms,
                     const Vertex& vertex, const CorrectionSet& corrections) {
  const auto model = make(uniforms, corrections);
  EXPECT_TRUE(model) << model.error().message;
  return bands.ShadeBoth(**model, vertex);
}

// The colour band of `vertex` shaded by `make`'s model with its own varying bands.
IntervalVec4 BandWith(ModelFactory make, const ValueMap& uniforms, const Vertex& vertex,
                      const CorrectionSet& corrections) {
  const auto model = make(uniforms, corrections);
  EXPECT_TRUE(model) << model.error().message;
  return testing::ShadeBand(**model, vertex);
}

}  // namespace

namespace vertex_colour_formula {
namespace {

// The vertex-colour models, flat and smooth: one suite run on each (they differ only in how the
// colour varyings are interpolated, and in their names).

/// One vertex-colour model under test.
struct VertexColourCase {
  std::string_view name;  // the name the model must give, and the test's suffix
  Result<std::unique_ptr<ShaderModel>> (*make)(const ValueMap&, const CorrectionSet&);
  int varying_count;            // the model's k*VaryingCount
  Interpolation interpolation;  // of every varying
};

constexpr VertexColourCase kCases[] = {
    {"flat", MakeFlatModel, kFlatVaryingCount, Interpolation::kFlat},
    {"smooth", MakeSmoothModel, kSmoothVaryingCount, Interpolation::kSmooth},
};

class ComposedVertexColourTest : public ::testing::TestWithParam<VertexColourCase> {
 protected:
  Result<std::unique_ptr<ShaderModel>> Make(const ValueMap& uniforms,
                                            const CorrectionSet& corrections = {}) const {
    return GetParam().make(uniforms, corrections);
  }
  std::size_t varying_count() const { return static_cast<std::size_t>(GetParam().varying_count); }
  std::string name() const { return std::string(GetParam().name); }
};

// Identity MVP.
ValueMap Uniforms() { return {{"MVPMatrix", Value::Mat4(glm::dmat4(1.0))}}; }

TEST_P(ComposedVertexColourTest, VertexColourPassesThroughUnlit) {
  // No light, no saturation: (0.25, 0.5, 0.75, 0.125) comes out as it went in.
  const auto model = Make(Uniforms());
  ASSERT_TRUE(model) << model.error().message;
  std::vector<double> varyings(varying_count());
  (*model)->Vertex(Vertex{glm::vec4(0.0f, 0.0f, 0.0f, 1.0f), glm::vec3(0.0f),
                          glm::vec4(0.25f, 0.5f, 0.75f, 0.125f)},
                   varyings.data());
  EXPECT_EQ((*model)->Fragment(varyings.data()), glm::dvec4(0.25, 0.5, 0.75, 0.125));
}

TEST_P(ComposedVertexColourTest, BandsAreTheVertexColourExactly) {
  // The colour is a vertex attribute, a float, passed through: a point at every stage.
  const auto model = Make(Uniforms());
  ASSERT_TRUE(model) << model.error().message;
  const glm::vec4 color(0.25f, 0.5f, 0.75f, 0.1f);
  std::vector<Interval> varyings(varying_count());
  (*model)->VertexBand(Vertex{glm::vec4(0.0f, 0.0f, 0.0f, 1.0f), glm::vec3(0.0f), color},
                       varyings.data());
  const IntervalVec4 band = (*model)->FragmentBand(varyings.data());
  for (glm::length_t i = 0; i < 4; ++i) {
    EXPECT_EQ(varyings[i].lo(), color[i]) << i;
    EXPECT_EQ(varyings[i].hi(), color[i]) << i;
    EXPECT_EQ(band[i].lo(), color[i]) << i;
    EXPECT_EQ(band[i].hi(), color[i]) << i;
  }
}

TEST_P(ComposedVertexColourTest, VaryingsAreTheFourColourChannelsInterpolatedAsDeclared) {
  const auto model = Make(Uniforms());
  ASSERT_TRUE(model);
  EXPECT_EQ((*model)->varyings(),
            std::vector<Interpolation>(varying_count(), GetParam().interpolation));
}

TEST_P(ComposedVertexColourTest, PositionIsTheMvpTimesTheVertexPosition) {
  // Scaling by 2 maps (1, 2, 3, 1) to (2, 4, 6, 1).
  glm::dmat4 mvp(2.0);
  mvp[3][3] = 1.0;
  const auto model = Make({{"MVPMatrix", Value::Mat4(mvp)}});
  ASSERT_TRUE(model);
  std::vector<double> varyings(varying_count());
  EXPECT_EQ(
      (*model)->Vertex(Vertex{glm::vec4(1.0f, 2.0f, 3.0f, 1.0f), glm::vec3(0.0f), glm::vec4(1.0f)},
                       varyings.data()),
      glm::dvec4(2.0, 4.0, 6.0, 1.0));
}

TEST_P(ComposedVertexColourTest, IsNamedAfterItsShader) {
  const auto model = Make(Uniforms());
  ASSERT_TRUE(model);
  EXPECT_EQ((*model)->name(), GetParam().name);
}

TEST_P(ComposedVertexColourTest, MissingMvpIsAnErrorNamingIt) {
  const auto model = Make(ValueMap{});
  ASSERT_FALSE(model);
  EXPECT_EQ(model.error().message,
            "reference model '" + name() + "' needs uniform 'MVPMatrix' (mat4)");
}

// The test name's suffix: the model's name.
std::string CaseName(const ::testing::TestParamInfo<VertexColourCase>& test) {
  return std::string(test.param.name);
}

INSTANTIATE_TEST_SUITE_P(FlatAndSmooth, ComposedVertexColourTest, ::testing::ValuesIn(kCases),
                         CaseName);

}  // namespace
}  // namespace vertex_colour_formula

namespace ambient_formula {
namespace {

// Identity MVP and ambient light `ambient`.
ValueMap Uniforms(const glm::dvec4& ambient) {
  return {
      {"MVPMatrix", Value::Mat4(glm::dmat4(1.0))},
      {"Ambient", Value::Vec4(ambient)},
  };
}

// Widest band, in float ULPs of the value, of a channel of the examples below: the colour times
// the ambient is one correctly rounded product, a point where it is a float (measured: 0 here).
constexpr double kBandUlps = 1;
constexpr testing::BandCheck kBands{kBandUlps, false};
using testing::Holds;
using testing::ShadeBand;
using testing::UlpsOf;

// The fragment colour of a vertex of colour `color`, shaded with its own varyings; the bands are
// checked to hold it (ShadeBoth).
glm::dvec4 Shade(const ValueMap& uniforms, const glm::vec4& color) {
  const auto model = MakeAmbientModel(uniforms);
  EXPECT_TRUE(model) << model.error().message;
  return kBands.ShadeBoth(**model, Vertex{glm::vec4(0.0f, 0.0f, 0.0f, 1.0f), glm::vec3(0.0f), color});
}

TEST(ComposedAmbientTest, ColourIsModulatedByTheAmbientLight) {
  // (0.5, 0.25, 1, 1) · (0.5, 0.5, 0.5, 1) = (0.25, 0.125, 0.5, 1), all exact.
  const glm::dvec4 color =
      Shade(Uniforms({0.5, 0.5, 0.5, 1.0}), glm::vec4(0.5f, 0.25f, 1.0f, 1.0f));
  EXPECT_EQ(color, glm::dvec4(0.25, 0.125, 0.5, 1.0));
}

TEST(ComposedAmbientTest, AlphaIsModulatedToo) {
  // Alpha 1 · ambient alpha 0.5 = 0.5.
  const glm::dvec4 color = Shade(Uniforms({1.0, 1.0, 1.0, 0.5}), glm::vec4(1.0f));
  EXPECT_EQ(color.a, 0.5);
}

TEST(ComposedAmbientTest, ProductSaturatesAtOne) {
  // (0.75, 0.25, 0.5, 1) · 2 = (1.5, 0.5, 1, 2) -> (1, 0.5, 1, 1).
  const glm::dvec4 color =
      Shade(Uniforms({2.0, 2.0, 2.0, 2.0}), glm::vec4(0.75f, 0.25f, 0.5f, 1.0f));
  EXPECT_EQ(color, glm::dvec4(1.0, 0.5, 1.0, 1.0));
}

TEST(ComposedAmbientTest, BandOfAnExactProductIsAPoint) {
  // (0.5, 0.25, 1, 1) · (0.5, 0.5, 0.5, 1): each product of floats is a float, which GLSL's
  // correctly rounded * must return.
  const auto model = MakeAmbientModel(Uniforms({0.5, 0.5, 0.5, 1.0}));
  ASSERT_TRUE(model);
  const IntervalVec4 band =
      ShadeBand(**model, Vertex{glm::vec4(0.0f, 0.0f, 0.0f, 1.0f), glm::vec3(0.0f),
                                glm::vec4(0.5f, 0.25f, 1.0f, 1.0f)});
  const glm::dvec4 expected(0.25, 0.125, 0.5, 1.0);
  for (glm::length_t i = 0; i < 4; ++i) {
    EXPECT_EQ(band[i].lo(), expected[i]) << i;
    EXPECT_EQ(band[i].hi(), expected[i]) << i;
  }
}

TEST(ComposedAmbientTest, BandOfARoundedProductIsItsTwoFloats) {
  // 0.1f · 0.3f is not a float: the band is the two floats either side of the exact product.
  const auto model = MakeAmbientModel(Uniforms(glm::dvec4(0.3f)));
  ASSERT_TRUE(model);
  const IntervalVec4 band = ShadeBand(
      **model, Vertex{glm::vec4(0.0f, 0.0f, 0.0f, 1.0f), glm::vec3(0.0f), glm::vec4(0.1f)});
  const double product = static_cast<double>(0.1f) * static_cast<double>(0.3f);
  EXPECT_LT(band.r.lo(), product);
  EXPECT_GT(band.r.hi(), product);
  EXPECT_EQ(UlpsOf(band.r, product), 1.0);
}

TEST(ComposedAmbientTest, VaryingsAreTheFourColourChannelsSmooth) {
  const auto model = MakeAmbientModel(Uniforms(glm::dvec4(1.0)));
  ASSERT_TRUE(model);
  EXPECT_EQ((*model)->varyings(),
            std::vector<Interpolation>(kAmbientVaryingCount, Interpolation::kSmooth));
}

TEST(ComposedAmbientTest, PositionIsTheMvpTimesTheVertexPosition) {
  // Scaling by 2 maps (1, 2, 3, 1) to (2, 4, 6, 1).
  glm::dmat4 mvp(2.0);
  mvp[3][3] = 1.0;
  ValueMap uniforms = Uniforms(glm::dvec4(1.0));
  uniforms["MVPMatrix"] = Value::Mat4(mvp);
  const auto model = MakeAmbientModel(uniforms);
  ASSERT_TRUE(model);
  std::vector<double> varyings(kAmbientVaryingCount);
  EXPECT_EQ(
      (*model)->Vertex(Vertex{glm::vec4(1.0f, 2.0f, 3.0f, 1.0f), glm::vec3(0.0f), glm::vec4(1.0f)},
                       varyings.data()),
      glm::dvec4(2.0, 4.0, 6.0, 1.0));
}

TEST(ComposedAmbientTest, IsNamedAmbient) {
  const auto model = MakeAmbientModel(Uniforms(glm::dvec4(1.0)));
  ASSERT_TRUE(model);
  EXPECT_EQ((*model)->name(), "ambient");
}

TEST(ComposedAmbientTest, MissingAmbientIsAnErrorNamingIt) {
  ValueMap uniforms = Uniforms(glm::dvec4(1.0));
  uniforms.erase("Ambient");
  const auto model = MakeAmbientModel(uniforms);
  ASSERT_FALSE(model);
  EXPECT_EQ(model.error().message, "reference model 'ambient' needs uniform 'Ambient' (vec4)");
}

TEST(ComposedAmbientTest, AmbientOfTheWrongTypeIsAnErrorNamingIt) {
  // directional.frag declares Ambient as vec3; ambient.frag needs vec4.
  ValueMap uniforms = Uniforms(glm::dvec4(1.0));
  uniforms["Ambient"] = Value::Vec3(glm::dvec3(1.0));
  const auto model = MakeAmbientModel(uniforms);
  ASSERT_FALSE(model);
  EXPECT_EQ(model.error().message, "reference model 'ambient' needs uniform 'Ambient' (vec4)");
}

}  // namespace
}  // namespace ambient_formula

namespace directional_formula {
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

// Widest band, in float ULPs of the value, of a varying or channel of the examples below where no
// comparison is undecided: measured 60, at 0.32 = 0.8^2 · 0.5 (pow's exp2(y · log2 x) with log2's
// absolute 2^-21 and exp2's 3.5 + 2|x| ULPs, on an N·H carrying the vertex normalize's 12 ULPs);
// diffuse only, 23 (0.4).
constexpr double kBandUlps = 64;
constexpr testing::BandCheck kBands{kBandUlps};
using testing::Holds;
using testing::ShadeBand;
using testing::UlpsOf;

// ShadeWith and BandWith of this formula's model.
glm::dvec4 Shade(const ValueMap& uniforms, const Vertex& vertex, const CorrectionSet& corrections = {}) {
  return ShadeWith(MakeDirectionalModel, kBands, uniforms, vertex, corrections);
}
IntervalVec4 ShadeBand(const ValueMap& uniforms, const Vertex& vertex,
                       const CorrectionSet& corrections = {}) {
  return BandWith(MakeDirectionalModel, uniforms, vertex, corrections);
}

TEST(ComposedDirectionalTest, DiffuseIsTheCosineBetweenNormalAndLight) {
  // N = (0,0,1), L = (0,0.6,0.8): N·L = 0.8; rgb = 0.5 · (0 + 1 · 0.8) = 0.4.
  ValueMap uniforms = BaseUniforms();
  uniforms["LightDirection"] = Value::Vec3({0.0, 0.6, 0.8});
  const glm::dvec4 color = Shade(uniforms, Facing(glm::vec4(0.5f, 0.5f, 0.5f, 1.0f)));
  EXPECT_NEAR(color.r, 0.4, kTolerance);
  EXPECT_NEAR(color.g, 0.4, kTolerance);
  EXPECT_NEAR(color.b, 0.4, kTolerance);
}

TEST(ComposedDirectionalTest, BacklitSurfaceGetsNoDiffuseButStillSpecular) {
  // L = (0,0,-1): N·L = -1, diffuse 0. H = (0,0.6,0.8): N·H = 0.8, specular 0.8^1 · 1 = 0.8,
  // not gated by the diffuse term: rgb = 0.5 · 0 + 0.8.
  ValueMap uniforms = BaseUniforms();
  uniforms["LightDirection"] = Value::Vec3({0.0, 0.0, -1.0});
  uniforms["HalfVector"] = Value::Vec3({0.0, 0.6, 0.8});
  uniforms["Strength"] = Value::Float(1.0);
  const glm::dvec4 color = Shade(uniforms, Facing(glm::vec4(0.5f, 0.5f, 0.5f, 1.0f)));
  EXPECT_NEAR(color.r, 0.8, kTolerance);
}

TEST(ComposedDirectionalTest, SpecularIsRaisedToTheShininessAndScaledByStrength) {
  // N·H = 0.8, Shininess 2, Strength 0.5: 0.8^2 · 0.5 = 0.32, added to a black surface's 0.
  ValueMap uniforms = BaseUniforms();
  uniforms["HalfVector"] = Value::Vec3({0.0, 0.6, 0.8});
  uniforms["Shininess"] = Value::Float(2.0);
  uniforms["Strength"] = Value::Float(0.5);
  const glm::dvec4 color = Shade(uniforms, Facing(glm::vec4(0.0f, 0.0f, 0.0f, 1.0f)));
  EXPECT_NEAR(color.r, 0.32, kTolerance);
}

TEST(ComposedDirectionalTest, SpecularIsZeroWhenTheHalfVectorFacesAway) {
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

TEST(ComposedDirectionalTest, LightColourScalesDiffuseAndSpecular) {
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

TEST(ComposedDirectionalTest, LightSaturatesAtOnePerChannel) {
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

TEST(ComposedDirectionalTest, AlphaPassesThroughUnlit) {
  // Ambient 2 saturates rgb; alpha is the vertex colour's 0.25, neither lit nor saturated.
  ValueMap uniforms = BaseUniforms();
  uniforms["Ambient"] = Value::Vec3({2.0, 2.0, 2.0});
  const glm::dvec4 color = Shade(uniforms, Facing(glm::vec4(0.5f, 0.5f, 0.5f, 0.25f)));
  EXPECT_EQ(color.r, 1.0);
  EXPECT_EQ(color.a, 0.25);
}

TEST(ComposedDirectionalTest, NormalIsNormalisedInTheVertexStage) {
  // NormalMatrix 2·I makes the normal (0,0,2); normalised back to (0,0,1), so N·L = 0.8,
  // rgb = 0.5 · 0.8 = 0.4 (not 0.8).
  ValueMap uniforms = BaseUniforms();
  uniforms["NormalMatrix"] = Value::Mat3(glm::dmat3(2.0));
  uniforms["LightDirection"] = Value::Vec3({0.0, 0.6, 0.8});
  const glm::dvec4 color = Shade(uniforms, Facing(glm::vec4(0.5f, 0.5f, 0.5f, 1.0f)));
  EXPECT_NEAR(color.r, 0.4, kTolerance);
}

TEST(ComposedDirectionalTest, InterpolatedNormalIsNotRenormalised) {
  // Halfway between unit normals (0.6,0,0.8) and (-0.6,0,0.8) the varying is (0,0,0.8); with
  // L = (0,0,1) the shader's diffuse is 0.8 (renormalising would give 1).
  const auto model = MakeDirectionalModel(BaseUniforms());
  ASSERT_TRUE(model);
  const double varyings[kDirectionalVaryingCount] = {1.0, 1.0, 1.0, 1.0, 0.0, 0.0, 0.8};
  EXPECT_EQ((*model)->Fragment(varyings).r, 0.8);
  kBands.FragmentBand(**model, varyings);
}

TEST(ComposedDirectionalTest, RenormalizeNormalOptionRenormalisesTheInterpolatedNormal) {
  // The varying (0,0,0.8) of the test above renormalised to (0,0,1): diffuse 1.
  const auto model = MakeDirectionalModel(BaseUniforms(), {Correction::kRenormalizeNormal});
  ASSERT_TRUE(model) << model.error().message;
  const double varyings[kDirectionalVaryingCount] = {1.0, 1.0, 1.0, 1.0, 0.0, 0.0, 0.8};
  EXPECT_EQ((*model)->Fragment(varyings).r, 1.0);
  kBands.FragmentBand(**model, varyings);
}

TEST(ComposedDirectionalTest, GateSpecularOptionDropsTheSpecularWhereTheDiffuseIsZero) {
  // The back-lit surface above: diffuse 0, so the gated specular is 0 instead of 0.8.
  ValueMap uniforms = BaseUniforms();
  uniforms["LightDirection"] = Value::Vec3({0.0, 0.0, -1.0});
  uniforms["HalfVector"] = Value::Vec3({0.0, 0.6, 0.8});
  uniforms["Strength"] = Value::Float(1.0);
  const glm::dvec4 color =
      Shade(uniforms, Facing(glm::vec4(0.5f, 0.5f, 0.5f, 1.0f)), {Correction::kGateSpecular});
  EXPECT_EQ(color.r, 0.0);
}

TEST(ComposedDirectionalTest, GateSpecularOptionKeepsTheSpecularWhereThereIsDiffuse) {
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

TEST(ComposedDirectionalTest, BandOfALitPixelIsAFewUlpsWide) {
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

TEST(ComposedDirectionalTest, ShininessZeroOnABackLitNormalGivesAnUndefinedBand) {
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

TEST(ComposedDirectionalTest, GatedSpecularKeepsAnUndefinedPowOutOfADecidedBand) {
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

TEST(ComposedDirectionalTest, VaryingsAreColourThenNormal) {
  ValueMap uniforms = BaseUniforms();
  uniforms["NormalMatrix"] = Value::Mat3(glm::dmat3(2.0));
  const auto model = MakeDirectionalModel(uniforms);
  ASSERT_TRUE(model);
  std::vector<double> varyings(kDirectionalVaryingCount);
  (*model)->Vertex(Facing(glm::vec4(0.25f, 0.5f, 0.75f, 1.0f)), varyings.data());
  EXPECT_EQ(varyings, (std::vector<double>{0.25, 0.5, 0.75, 1.0, 0.0, 0.0, 1.0}));
}

TEST(ComposedDirectionalTest, FragmentOnlyRenormalisationPassesTheTransformedNormalUnnormalised) {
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

TEST(ComposedDirectionalTest, AllVaryingsAreSmooth) {
  const auto model = MakeDirectionalModel(BaseUniforms());
  ASSERT_TRUE(model);
  EXPECT_EQ((*model)->varyings(),
            std::vector<Interpolation>(kDirectionalVaryingCount, Interpolation::kSmooth));
}

TEST(ComposedDirectionalTest, PositionIsTheMvpTimesTheVertexPosition) {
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

TEST(ComposedDirectionalTest, IsNamedDirectional) {
  const auto model = MakeDirectionalModel(BaseUniforms());
  ASSERT_TRUE(model);
  EXPECT_EQ((*model)->name(), "directional");
}

TEST(ComposedDirectionalTest, MissingUniformIsAnErrorNamingIt) {
  ValueMap uniforms = BaseUniforms();
  uniforms.erase("Shininess");
  const auto model = MakeDirectionalModel(uniforms);
  ASSERT_FALSE(model);
  EXPECT_EQ(model.error().message,
            "reference model 'directional' needs uniform 'Shininess' (float)");
}

TEST(ComposedDirectionalTest, UniformOfTheWrongTypeIsAnErrorNamingIt) {
  ValueMap uniforms = BaseUniforms();
  uniforms["NormalMatrix"] = Value::Mat4(glm::dmat4(1.0));
  const auto model = MakeDirectionalModel(uniforms);
  ASSERT_FALSE(model);
  EXPECT_EQ(model.error().message,
            "reference model 'directional' needs uniform 'NormalMatrix' (mat3)");
}

}  // namespace
}  // namespace directional_formula

namespace point_formula {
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

// Widest band, in float ULPs of the value, of a varying or channel of the examples below where no
// comparison is undecided: measured 224 (ULPs of the binade below 0.125, the double value being
// just under it), at the specular (N·H)^2 · 0.5 · 1/2 with H = normalize(L + E) of an L already
// divided by its length; diffuse only, 49 (0.4), attenuated 1/3, 55.
constexpr double kBandUlps = 256;
constexpr testing::BandCheck kBands{kBandUlps};
using testing::Holds;
using testing::ShadeBand;
using testing::UlpsOf;

// ShadeWith and BandWith of this formula's model.
glm::dvec4 Shade(const ValueMap& uniforms, const Vertex& vertex, const CorrectionSet& corrections = {}) {
  return ShadeWith(MakePointModel, kBands, uniforms, vertex, corrections);
}
IntervalVec4 ShadeBand(const ValueMap& uniforms, const Vertex& vertex,
                       const CorrectionSet& corrections = {}) {
  return BandWith(MakePointModel, uniforms, vertex, corrections);
}

TEST(ComposedPointTest, DiffuseIsTheCosineTowardTheLight) {
  // Light at (0,1.2,1.6): distance 2, direction (0,0.6,0.8), N·L = 0.8; rgb = 0.5 · 0.8 = 0.4.
  ValueMap uniforms = BaseUniforms();
  uniforms["LightPosition"] = Value::Vec3({0.0, 1.2, 1.6});
  const glm::dvec4 color = Shade(uniforms, Facing(glm::vec4(0.5f, 0.5f, 0.5f, 1.0f)));
  EXPECT_NEAR(color.r, 0.4, kTolerance);
}

TEST(ComposedPointTest, LightIsAttenuatedByItsDistance) {
  // Distance 2 with c = 1, l = 0.5, q = 0.25: attenuation 1 / (1 + 1 + 1) = 1/3; N·L = 1, so a
  // white surface gets 1 · (0 + 1 · 1 · 1/3) = 1/3.
  ValueMap uniforms = BaseUniforms();
  uniforms["LinearAttenuation"] = Value::Float(0.5);
  uniforms["QuadraticAttenuation"] = Value::Float(0.25);
  const glm::dvec4 color = Shade(uniforms, Facing(glm::vec4(1.0f)));
  EXPECT_EQ(color.r, 1.0 / 3.0);
}

TEST(ComposedPointTest, SpecularIsRaisedToTheShininessScaledByStrengthAndAttenuated) {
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

TEST(ComposedPointTest, NoSpecularWhereTheDiffuseIsZero) {
  // Light at (2,0,0), in the surface's plane: N·L = 0. H = normalize(1,0,1) still has
  // N·H = 1/sqrt(2) > 0, which with Strength 1 would add 0.71; the gate makes it 0.
  ValueMap uniforms = BaseUniforms();
  uniforms["LightPosition"] = Value::Vec3({2.0, 0.0, 0.0});
  uniforms["Strength"] = Value::Float(1.0);
  const glm::dvec4 color = Shade(uniforms, Facing(glm::vec4(0.0f, 0.0f, 0.0f, 1.0f)));
  EXPECT_EQ(color.r, 0.0);
}

TEST(ComposedPointTest, AmbientIsNotAttenuated) {
  // No diffuse (light in the plane), attenuation 1/4 (c = 4): rgb = 1 · 0.25, not 0.0625.
  ValueMap uniforms = BaseUniforms();
  uniforms["LightPosition"] = Value::Vec3({2.0, 0.0, 0.0});
  uniforms["Ambient"] = Value::Vec3({0.25, 0.25, 0.25});
  uniforms["ConstantAttenuation"] = Value::Float(4.0);
  const glm::dvec4 color = Shade(uniforms, Facing(glm::vec4(1.0f)));
  EXPECT_EQ(color.r, 0.25);
}

TEST(ComposedPointTest, AlphaPassesThroughUnlit) {
  // Ambient 2 saturates rgb at 1; alpha is the vertex colour's 0.25.
  ValueMap uniforms = BaseUniforms();
  uniforms["Ambient"] = Value::Vec3({2.0, 2.0, 2.0});
  const glm::dvec4 color = Shade(uniforms, Facing(glm::vec4(0.5f, 0.5f, 0.5f, 0.25f)));
  EXPECT_EQ(color.r, 1.0);
  EXPECT_EQ(color.a, 0.25);
}

TEST(ComposedPointTest, LightVectorIsFromTheEyeSpacePosition) {
  // MVMatrix moves the vertex to (0,0,-2), 4 from the light; c = 0, l = 1: attenuation
  // 1 / 4 = 0.25 (the object-space origin would give 0.5).
  ValueMap uniforms = BaseUniforms();
  uniforms["MVMatrix"] = Value::Mat4(Translation({0.0, 0.0, -2.0}));
  uniforms["ConstantAttenuation"] = Value::Float(0.0);
  uniforms["LinearAttenuation"] = Value::Float(1.0);
  const glm::dvec4 color = Shade(uniforms, Facing(glm::vec4(1.0f)));
  EXPECT_EQ(color.r, 0.25);
}

TEST(ComposedPointTest, InterpolatedNormalIsNotRenormalised) {
  // Halfway between unit normals (0.6,0,0.8) and (-0.6,0,0.8) the varying is (0,0,0.8); with
  // L = (0,0,1) the shader's diffuse is 0.8 (renormalising would give 1).
  const auto model = MakePointModel(BaseUniforms());
  ASSERT_TRUE(model);
  const double varyings[kPointVaryingCount] = {1.0, 1.0, 1.0, 1.0, 0.0, 0.0,
                                               0.8, 0.0, 0.0, 0.0, 1.0};
  EXPECT_EQ((*model)->Fragment(varyings).r, 0.8);
  kBands.FragmentBand(**model, varyings);
}

TEST(ComposedPointTest, RenormalizeNormalOptionRenormalisesTheInterpolatedNormal) {
  // The varying (0,0,0.8) of the test above renormalised to (0,0,1): diffuse 1.
  const auto model = MakePointModel(BaseUniforms(), {Correction::kRenormalizeNormal});
  ASSERT_TRUE(model) << model.error().message;
  const double varyings[kPointVaryingCount] = {1.0, 1.0, 1.0, 1.0, 0.0, 0.0,
                                               0.8, 0.0, 0.0, 0.0, 1.0};
  EXPECT_EQ((*model)->Fragment(varyings).r, 1.0);
  kBands.FragmentBand(**model, varyings);
}

TEST(ComposedPointTest, BandOfALitPixelIsAFewUlpsWide) {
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

TEST(ComposedPointTest, GateAtADiffuseOfExactlyZeroIsDecidedAndLeavesExactlyTheAmbient) {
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

TEST(ComposedPointTest, GateAtALightInTheSurfacesPlaneIsUndecided) {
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

TEST(ComposedPointTest, VaryingsAreColourNormalThenEyeSpacePosition) {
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

TEST(ComposedPointTest, AllVaryingsAreSmooth) {
  const auto model = MakePointModel(BaseUniforms());
  ASSERT_TRUE(model);
  EXPECT_EQ((*model)->varyings(),
            std::vector<Interpolation>(kPointVaryingCount, Interpolation::kSmooth));
}

TEST(ComposedPointTest, PositionIsTheMvpTimesTheVertexPosition) {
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

TEST(ComposedPointTest, IsNamedPoint) {
  const auto model = MakePointModel(BaseUniforms());
  ASSERT_TRUE(model);
  EXPECT_EQ((*model)->name(), "point");
}

TEST(ComposedPointTest, MissingUniformIsAnErrorNamingIt) {
  ValueMap uniforms = BaseUniforms();
  uniforms.erase("QuadraticAttenuation");
  const auto model = MakePointModel(uniforms);
  ASSERT_FALSE(model);
  EXPECT_EQ(model.error().message,
            "reference model 'point' needs uniform 'QuadraticAttenuation' (float)");
}

}  // namespace
}  // namespace point_formula

namespace point_vertex_formula {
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

TEST(ComposedPointVertexTest, VaryingsAreColourNormalLightDirectionHalfVectorThenAttenuation) {
  // Light 2 above the origin: LightDirection (0,0,2)/2 = (0,0,1), HalfVector
  // normalize((0,0,1) + (0,0,1)) = (0,0,1); c = 1, l = 0.5, q = 0.25: 1 / (1 + 1 + 1) = 1/3.
  ValueMap uniforms = BaseUniforms();
  uniforms["LinearAttenuation"] = Value::Float(0.5);
  uniforms["QuadraticAttenuation"] = Value::Float(0.25);
  EXPECT_EQ(VaryingsOf(uniforms, Facing(glm::vec4(0.25f, 0.5f, 0.75f, 1.0f))),
            (std::vector<double>{0.25, 0.5, 0.75, 1.0, 0.0, 0.0, 1.0, 0.0, 0.0, 1.0, 0.0, 0.0, 1.0,
                                 1.0 / 3.0}));
}

TEST(ComposedPointVertexTest, AllVaryingsAreSmooth) {
  const auto model = MakePointVertexModel(BaseUniforms());
  ASSERT_TRUE(model);
  EXPECT_EQ((*model)->varyings(),
            std::vector<Interpolation>(kPointVertexVaryingCount, Interpolation::kSmooth));
}

TEST(ComposedPointVertexTest, FragmentAttenuatesTheDiffuse) {
  // N·L = 1, attenuation 0.5: a white surface gets 1 · (0 + 1 · 1 · 0.5) = 0.5.
  const auto model = MakePointVertexModel(BaseUniforms());
  ASSERT_TRUE(model);
  const std::vector<double> varyings = FragmentVaryings({0, 0, 1}, {0, 0, 1}, {0, 0, 1}, 0.5);
  EXPECT_EQ((*model)->Fragment(varyings.data()).r, 0.5);
  kBands.FragmentBand(**model, varyings.data());
}

TEST(ComposedPointVertexTest, FragmentAttenuatesTheSpecular) {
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

TEST(ComposedPointVertexTest, NoSpecularWhereTheDiffuseIsZero) {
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

TEST(ComposedPointVertexTest, BandOfALitPixelIsAFewUlpsWide) {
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

TEST(ComposedPointVertexTest, GateAtAnInterpolatedDiffuseOfExactlyZeroIsDecided) {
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

TEST(ComposedPointVertexTest, InterpolatedLightDirectionIsNotRenormalised) {
  // Halfway between light directions (0.6,0,0.8) and (-0.6,0,0.8) the varying is (0,0,0.8):
  // diffuse 0.8 (renormalising would give 1).
  const auto model = MakePointVertexModel(BaseUniforms());
  ASSERT_TRUE(model);
  const std::vector<double> varyings = FragmentVaryings({0, 0, 1}, {0, 0, 0.8}, {0, 0, 1}, 1.0);
  EXPECT_EQ((*model)->Fragment(varyings.data()).r, 0.8);
  kBands.FragmentBand(**model, varyings.data());
}

TEST(ComposedPointVertexTest, LightVectorIsFromTheObjectSpacePosition) {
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

TEST(ComposedPointVertexTest, EyePositionOptionTakesTheLightVectorFromTheEyeSpacePosition) {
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

TEST(ComposedPointVertexTest, EyePositionOptionNeedsTheModelViewUniform) {
  const auto model = MakePointVertexModel(BaseUniforms(), {Correction::kLightVectorFromEye});
  ASSERT_FALSE(model);
  EXPECT_EQ(model.error().message,
            "reference model 'point_vertex' needs uniform 'MVMatrix' (mat4)");
}

TEST(ComposedPointVertexTest, ObjectPositionNeedsNoSceneQuantity) {
  // BaseUniforms has no MVMatrix.
  const auto model =
      MakePointVertexModel(BaseUniforms(), {});
  EXPECT_TRUE(model) << model.error().message;
}

TEST(ComposedPointVertexTest, PositionIsTheMvpTimesTheVertexPosition) {
  // A translation by (1,2,3) moves (1,1,1,1) to (2,3,4,1).
  ValueMap uniforms = BaseUniforms();
  uniforms["MVPMatrix"] = Value::Mat4(Translation({1.0, 2.0, 3.0}));
  const auto model = MakePointVertexModel(uniforms);
  ASSERT_TRUE(model);
  std::vector<double> varyings(kPointVertexVaryingCount);
  EXPECT_EQ((*model)->Vertex(Facing(glm::vec4(1.0f), glm::vec3(1.0f)), varyings.data()),
            glm::dvec4(2.0, 3.0, 4.0, 1.0));
}

TEST(ComposedPointVertexTest, IsNamedPointVertex) {
  const auto model = MakePointVertexModel(BaseUniforms());
  ASSERT_TRUE(model);
  EXPECT_EQ((*model)->name(), "point_vertex");
}

TEST(ComposedPointVertexTest, MissingUniformIsAnErrorNamingIt) {
  ValueMap uniforms = BaseUniforms();
  uniforms.erase("EyeDirection");
  const auto model = MakePointVertexModel(uniforms);
  ASSERT_FALSE(model);
  EXPECT_EQ(model.error().message,
            "reference model 'point_vertex' needs uniform 'EyeDirection' (vec3)");
}

}  // namespace
}  // namespace point_vertex_formula

namespace spot_formula {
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

// Widest band, in float ULPs of the value, of a varying or channel of the examples below where no
// comparison is undecided: measured 104, at 0.64 = 0.8^2 (pow of spotCos = L·(-axis) with L
// divided by its length); exponent 1, 71 (0.8 / 3).
constexpr double kBandUlps = 128;
constexpr testing::BandCheck kBands{kBandUlps};
using testing::Holds;
using testing::ShadeBand;
using testing::UlpsOf;

// ShadeWith and BandWith of this formula's model.
glm::dvec4 Shade(const ValueMap& uniforms, const Vertex& vertex) {
  return ShadeWith(MakeSpotModel, kBands, uniforms, vertex, {});
}
IntervalVec4 ShadeBand(const ValueMap& uniforms, const Vertex& vertex) {
  return BandWith(MakeSpotModel, uniforms, vertex, {});
}

TEST(ComposedSpotTest, InsideTheConeTheLightIsScaledBySpotCosToTheExponent) {
  // Cone axis (0,-0.6,-0.8), direction from the light (0,0,-1): spotCos = L·(-axis) = 0.8, not
  // below 0.5; exponent 2: attenuation 1 · 0.8^2 = 0.64; N·L = 1 on a white surface: 0.64.
  ValueMap uniforms = BaseUniforms();
  uniforms["ConeDirection"] = Value::Vec3({0.0, -0.6, -0.8});
  uniforms["SpotExponent"] = Value::Float(2.0);
  const glm::dvec4 color = Shade(uniforms, Facing(glm::vec4(1.0f)));
  EXPECT_NEAR(color.r, 0.64, kTolerance);
}

TEST(ComposedSpotTest, OutsideTheConeOnlyAmbientRemains) {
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

TEST(ComposedSpotTest, SpotCosEqualToTheCutoffIsInside) {
  // On the axis spotCos = 1 = SpotCosCutoff, not below it: lit, 1 · 1^1 · N·L = 1.
  ValueMap uniforms = BaseUniforms();
  uniforms["SpotCosCutoff"] = Value::Float(1.0);
  const glm::dvec4 color = Shade(uniforms, Facing(glm::vec4(1.0f)));
  EXPECT_EQ(color.r, 1.0);
}

TEST(ComposedSpotTest, ConeIsMeasuredAlongTheDirectionFromTheLight) {
  // A cone pointing up, away from the surface: spotCos = (0,0,1)·(0,0,-1) = -1, outside.
  ValueMap uniforms = BaseUniforms();
  uniforms["ConeDirection"] = Value::Vec3({0.0, 0.0, 1.0});
  const glm::dvec4 color = Shade(uniforms, Facing(glm::vec4(1.0f)));
  EXPECT_EQ(color.r, 0.0);
}

TEST(ComposedSpotTest, ConeScalesTheDistanceAttenuation) {
  // Distance 2 with c = 1, l = 0.5, q = 0.25 gives 1/3; spotCos 0.8 to the exponent 1:
  // 0.8 / 3 = 0.26666666666666666 on a white surface.
  ValueMap uniforms = BaseUniforms();
  uniforms["ConeDirection"] = Value::Vec3({0.0, -0.6, -0.8});
  uniforms["LinearAttenuation"] = Value::Float(0.5);
  uniforms["QuadraticAttenuation"] = Value::Float(0.25);
  const glm::dvec4 color = Shade(uniforms, Facing(glm::vec4(1.0f)));
  EXPECT_NEAR(color.r, 0.8 / 3.0, kTolerance);
}

TEST(ComposedSpotTest, BandInsideTheConeIsAFewUlpsWide) {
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

TEST(ComposedSpotTest, ConeEdgeAtTheCutoffGivesABandSpanningBothBranches) {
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

TEST(ComposedSpotTest, OutsideTheConeTheBandIsExactlyTheAmbient) {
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

TEST(ComposedSpotTest, DecidedOutsideKeepsAnUndefinedPowOut) {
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

TEST(ComposedSpotTest, InterpolatedNormalIsNotRenormalised) {
  // Normal varying (0,0,0.8), L = (0,0,1) on the cone's axis: diffuse 0.8.
  const auto model = MakeSpotModel(BaseUniforms());
  ASSERT_TRUE(model);
  const double varyings[kSpotVaryingCount] = {1.0, 1.0, 1.0, 1.0, 0.0, 0.0,
                                              0.8, 0.0, 0.0, 0.0, 1.0};
  EXPECT_EQ((*model)->Fragment(varyings).r, 0.8);
  kBands.FragmentBand(**model, varyings);
}

TEST(ComposedSpotTest, RenormalizeNormalOptionRenormalisesTheInterpolatedNormal) {
  // The varying (0,0,0.8) of the test above renormalised to (0,0,1): diffuse 1.
  const auto model = MakeSpotModel(BaseUniforms(), {Correction::kRenormalizeNormal});
  ASSERT_TRUE(model) << model.error().message;
  const double varyings[kSpotVaryingCount] = {1.0, 1.0, 1.0, 1.0, 0.0, 0.0,
                                              0.8, 0.0, 0.0, 0.0, 1.0};
  EXPECT_EQ((*model)->Fragment(varyings).r, 1.0);
  kBands.FragmentBand(**model, varyings);
}

TEST(ComposedSpotTest, AllVaryingsAreSmooth) {
  const auto model = MakeSpotModel(BaseUniforms());
  ASSERT_TRUE(model);
  EXPECT_EQ((*model)->varyings(),
            std::vector<Interpolation>(kSpotVaryingCount, Interpolation::kSmooth));
}

TEST(ComposedSpotTest, IsNamedSpot) {
  const auto model = MakeSpotModel(BaseUniforms());
  ASSERT_TRUE(model);
  EXPECT_EQ((*model)->name(), "spot");
}

TEST(ComposedSpotTest, MissingConeUniformIsAnErrorNamingIt) {
  ValueMap uniforms = BaseUniforms();
  uniforms.erase("SpotCosCutoff");
  const auto model = MakeSpotModel(uniforms);
  ASSERT_FALSE(model);
  EXPECT_EQ(model.error().message, "reference model 'spot' needs uniform 'SpotCosCutoff' (float)");
}

}  // namespace
}  // namespace spot_formula

namespace fog_formula {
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

// ShadeWith and BandWith of this formula's model.
glm::dvec4 Shade(const ValueMap& uniforms, const Vertex& vertex, const CorrectionSet& corrections = {}) {
  return ShadeWith(MakeFogModel, kBands, uniforms, vertex, corrections);
}
IntervalVec4 ShadeBand(const ValueMap& uniforms, const Vertex& vertex,
                       const CorrectionSet& corrections = {}) {
  return BandWith(MakeFogModel, uniforms, vertex, corrections);
}

// At ptloc (0, -5, ±1/64) both densities are full (de = 25 · smoothstep(0, 6, 6) = 25,
// di = 45 · smoothstep(0, 4, 7) = 45), so the red channel is 1 · e^-(25/64) + 0.5 ·
// (1 - e^-(45/64)) = 0.676633846161729 + 0.5 · 0.5049641030738015. (1/64 is exact in float.)
constexpr float kNearDepth = 1.0f / 64.0f;
constexpr double kFullDensityRed = 0.9291158976986297;

TEST(ComposedFogTest, FogExtinguishesAndInScattersTheColour) {
  EXPECT_NEAR(Shade(BaseUniforms(), At({0.0f, -5.0f, kNearDepth})).r, kFullDensityRed, kTolerance);
}

TEST(ComposedFogTest, DistanceIsTheMagnitudeOfClipZ) {
  // length(ptloc.z) of z = -1/64 is 1/64: the same fog as above.
  EXPECT_NEAR(Shade(BaseUniforms(), At({0.0f, -5.0f, -kNearDepth})).r, kFullDensityRed, kTolerance);
}

TEST(ComposedFogTest, HeightIsClipY) {
  // ptloc.y = 2 is above both layers (smoothstep(0, 6, -1) = smoothstep(0, 4, 0) = 0): no fog at
  // any distance.
  EXPECT_EQ(Shade(BaseUniforms(), At({0.0f, 2.0f, 0.5f})), glm::dvec4(kColor));
}

TEST(ComposedFogTest, AlphaIsFoggedToo) {
  // Alpha 1 · e^-(25/64) + fog alpha 0 · (1 - e^-(45/64)) = 0.676633846161729.
  EXPECT_NEAR(Shade(BaseUniforms(), At({0.0f, -5.0f, kNearDepth})).a, 0.676633846161729,
              kTolerance);
}

TEST(ComposedFogTest, FarAwayTheColourIsTheFogColour) {
  // Distance 10 at full density: extinction e^-250 leaves 1e-109 of the colour, in-scattering
  // 1 - e^-450 rounds to 1: rgb = 0.5 exactly.
  const glm::dvec4 color = Shade(BaseUniforms(), At({0.0f, -5.0f, 10.0f}));
  EXPECT_EQ(color.r, 0.5);
  EXPECT_EQ(color.g, 0.5);
  EXPECT_EQ(color.b, 0.5);
}

TEST(ComposedFogTest, EnableFogZeroLeavesTheColourUnchanged) {
  ValueMap uniforms = BaseUniforms();
  uniforms["enable_fog"] = Value::Int(0);
  EXPECT_EQ(Shade(uniforms, At({0.0f, -5.0f, kNearDepth})), glm::dvec4(kColor));
}

TEST(ComposedFogTest, EnableFogOtherThanOneLeavesTheColourUnchanged) {
  // The shader tests enable_fog == 1, so 2 is off too.
  ValueMap uniforms = BaseUniforms();
  uniforms["enable_fog"] = Value::Int(2);
  EXPECT_EQ(Shade(uniforms, At({0.0f, -5.0f, kNearDepth})), glm::dvec4(kColor));
}

TEST(ComposedFogTest, BandOfAFoggedPixelIsAFewUlpsWide) {
  // The full-density example: exp's (3 + 2|x|)-ULP allowance (llvmpipe's exp2 plus its argument
  // reduction) on both exponentials, then the sum.
  const IntervalVec4 band = ShadeBand(BaseUniforms(), At({0.0f, -5.0f, kNearDepth}));
  EXPECT_TRUE(Holds(band.r, kFullDensityRed));
  EXPECT_GT(band.r.Width(), 0.0);
  EXPECT_LE(UlpsOf(band.r, kFullDensityRed), kBandUlps);
}

TEST(ComposedFogTest, BandWithFogOffIsTheColourExactly) {
  ValueMap uniforms = BaseUniforms();
  uniforms["enable_fog"] = Value::Int(0);
  const IntervalVec4 band = ShadeBand(uniforms, At({0.0f, -5.0f, kNearDepth}));
  for (glm::length_t i = 0; i < 4; ++i) {
    EXPECT_EQ(band[i].lo(), kColor[i]) << i;
    EXPECT_EQ(band[i].hi(), kColor[i]) << i;
  }
}

TEST(ComposedFogTest, VaryingsAreColourThenPtloc) {
  // VP translates the origin to ptloc (1,2,3,1).
  ValueMap uniforms = BaseUniforms();
  uniforms["VP"] = Value::Mat4(Translation({1.0, 2.0, 3.0}));
  const auto model = MakeFogModel(uniforms);
  ASSERT_TRUE(model);
  std::vector<double> varyings(kFogVaryingCount);
  (*model)->Vertex(At({0.0f, 0.0f, 0.0f}), varyings.data());
  EXPECT_EQ(varyings, (std::vector<double>{1.0, 0.5, 0.0, 1.0, 1.0, 2.0, 3.0, 1.0}));
}

TEST(ComposedFogTest, PositionIsPtloc) {
  ValueMap uniforms = BaseUniforms();
  uniforms["VP"] = Value::Mat4(Translation({1.0, 2.0, 3.0}));
  const auto model = MakeFogModel(uniforms);
  ASSERT_TRUE(model);
  std::vector<double> varyings(kFogVaryingCount);
  EXPECT_EQ((*model)->Vertex(At({1.0f, 1.0f, 1.0f}), varyings.data()),
            glm::dvec4(2.0, 3.0, 4.0, 1.0));
}

TEST(ComposedFogTest, AllVaryingsAreSmooth) {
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

TEST(ComposedFogTest, EyeSpaceVaryingsAreColourEyePositionThenWorldHeight) {
  const auto model = MakeFogModel(EyeSpaceUniforms(), {Correction::kFogSpaceEye});
  ASSERT_TRUE(model) << model.error().message;
  std::vector<double> varyings(kFogVaryingCount);
  (*model)->Vertex(At({0.0f, 0.0f, 0.0f}), varyings.data());
  EXPECT_EQ(varyings, (std::vector<double>{1.0, 0.5, 0.0, 1.0, 0.0, 0.0, -1.0 / 64.0, -5.0}));
}

TEST(ComposedFogTest, EyeSpaceOptionTakesDistanceFromTheEyeAndHeightFromTheWorld) {
  // ptloc = (0,0,0,1) would give no fog (z = 0); eye distance 1/64 and world height -5 give
  // the full-density fog.
  const glm::dvec4 color =
      Shade(EyeSpaceUniforms(), At({0.0f, 0.0f, 0.0f}), {Correction::kFogSpaceEye});
  EXPECT_NEAR(color.r, kFullDensityRed, kTolerance);
}

TEST(ComposedFogTest, ClipSpaceIgnoresTheSceneTransforms) {
  // The same vertex as above without the option: ptloc.z = 0, no fog.
  EXPECT_EQ(Shade(EyeSpaceUniforms(), At({0.0f, 0.0f, 0.0f})), glm::dvec4(kColor));
}

TEST(ComposedFogTest, EyeSpaceOptionNeedsTheModelViewAndModelUniforms) {
  const auto model = MakeFogModel(BaseUniforms(), {Correction::kFogSpaceEye});
  ASSERT_FALSE(model);
  EXPECT_EQ(model.error().message, "reference model 'fog' needs uniform 'MV' (mat4)");
}

TEST(ComposedFogTest, ClipSpaceNeedsNoSceneQuantity) {
  // BaseUniforms has no M or MV.
  const auto model = MakeFogModel(BaseUniforms(), {});
  EXPECT_TRUE(model) << model.error().message;
}

TEST(ComposedFogTest, IsNamedFog) {
  const auto model = MakeFogModel(BaseUniforms());
  ASSERT_TRUE(model);
  EXPECT_EQ((*model)->name(), "fog");
}

TEST(ComposedFogTest, EnableFogOfTheWrongTypeIsAnErrorNamingIt) {
  // fog.frag declares `uniform int enable_fog`.
  ValueMap uniforms = BaseUniforms();
  uniforms["enable_fog"] = Value::Float(1.0);
  const auto model = MakeFogModel(uniforms);
  ASSERT_FALSE(model);
  EXPECT_EQ(model.error().message, "reference model 'fog' needs uniform 'enable_fog' (int)");
}

TEST(ComposedFogTest, MissingUniformIsAnErrorNamingIt) {
  ValueMap uniforms = BaseUniforms();
  uniforms.erase("fog_color");
  const auto model = MakeFogModel(uniforms);
  ASSERT_FALSE(model);
  EXPECT_EQ(model.error().message, "reference model 'fog' needs uniform 'fog_color' (vec4)");
}

}  // namespace
}  // namespace fog_formula

namespace superbible_formula {
namespace {

// What the two SuperBible models share (the compositions of reference/composition.h): Phong's
// reflection model with albedos, the normal transform and its option, the vertex position and the
// uniforms' errors. One suite run on each of gouraud (lit per vertex) and phong (lit per fragment);
// what only one of them does is in the gouraud and phong sections below.

using testing::Holds;
using testing::InFront;
using testing::kSuperBibleBandUlps;
using testing::kSuperBibleTolerance;
using testing::UlpsOf;

/// One SuperBible model under test.
struct SuperBibleCase {
  std::string_view name;  // the name the model must give, and the test's suffix
  testing::SuperBibleFactory make;
  int varying_count;               // the model's k*VaryingCount
  bool ambient;                    // the shader declares a vec3 ambient (SuperBibleUniforms)
  std::string_view required;       // a uniform the model needs
  std::string_view required_type;  // its type, as the error names it
};

constexpr SuperBibleCase kCases[] = {
    {"gouraud", MakeGouraudModel, kGouraudVaryingCount, true, "specular_power", "float"},
    {"phong", MakePhongModel, kPhongVaryingCount, false, "light_pos", "vec3"},
};

class ComposedSuperBibleTest : public ::testing::TestWithParam<SuperBibleCase> {
 protected:
  ValueMap BaseUniforms() const { return testing::SuperBibleUniforms(GetParam().ambient); }
  // The specular example: L = (0,0.6,0.8), no diffuse albedo, specular albedo (1, 0.5, 0.25) to
  // the power 2.
  ValueMap SpecularExample() const {
    ValueMap uniforms = BaseUniforms();
    uniforms["light_pos"] = Value::Vec3({0.0, 1.2, -0.4});
    uniforms["diffuse_albedo"] = Value::Vec3({0.0, 0.0, 0.0});
    uniforms["specular_albedo"] = Value::Vec3({1.0, 0.5, 0.25});
    uniforms["specular_power"] = Value::Float(2.0);
    return uniforms;
  }
  Result<std::unique_ptr<ShaderModel>> Make(const ValueMap& uniforms,
                                            const CorrectionSet& corrections = {}) const {
    return GetParam().make(uniforms, corrections);
  }
  glm::dvec4 Shade(const ValueMap& uniforms, const Vertex& vertex,
                   const CorrectionSet& corrections = {}) const {
    return testing::ShadeExample(GetParam().make, uniforms, vertex, corrections);
  }
  IntervalVec4 ShadeBand(const ValueMap& uniforms, const Vertex& vertex) const {
    return testing::ShadeExampleBand(GetParam().make, uniforms, vertex);
  }
  std::string name() const { return std::string(GetParam().name); }
};

// mv_matrix scaling by (1, 3, 1), as in the lecture's non-uniform-scale defect.
glm::dmat4 ScaleY3() {
  glm::dmat4 m(1.0);
  m[1][1] = 3.0;
  return m;
}

TEST_P(ComposedSuperBibleTest, DiffuseIsTheCosineTimesTheAlbedo) {
  // Light at (0,1.2,-0.4): L = normalize(0,1.2,1.6) = (0,0.6,0.8), N·L = 0.8;
  // 0.8 · (0.5, 0.25, 1) = (0.4, 0.2, 0.8).
  ValueMap uniforms = BaseUniforms();
  uniforms["light_pos"] = Value::Vec3({0.0, 1.2, -0.4});
  const glm::dvec4 color = Shade(uniforms, InFront());
  EXPECT_NEAR(color.r, 0.4, kSuperBibleTolerance);
  EXPECT_NEAR(color.g, 0.2, kSuperBibleTolerance);
  EXPECT_NEAR(color.b, 0.8, kSuperBibleTolerance);
}

TEST_P(ComposedSuperBibleTest, SpecularIsTheReflectedCosineToThePowerTimesTheAlbedo) {
  // L = (0,0.6,0.8) as above: R = reflect(-L, N) = (0,-0.6,-0.8) + 2 · 0.8 · (0,0,1)
  // = (0,-0.6,0.8); V = (0,0,1): R·V = 0.8, to the power 2 is 0.64;
  // 0.64 · (1, 0.5, 0.25) = (0.64, 0.32, 0.16), no diffuse albedo.
  const ValueMap uniforms = SpecularExample();
  const glm::dvec4 color = Shade(uniforms, InFront());
  EXPECT_NEAR(color.r, 0.64, kSuperBibleTolerance);
  EXPECT_NEAR(color.g, 0.32, kSuperBibleTolerance);
  EXPECT_NEAR(color.b, 0.16, kSuperBibleTolerance);
}

TEST_P(ComposedSuperBibleTest, BandOfALitVertexOrPixelIsAFewUlpsWide) {
  // The specular example: R·V = 0.8 squared, times the albedo 1: r = 0.64, from the vertex stage
  // (gouraud) or per fragment (phong).
  const ValueMap uniforms = SpecularExample();
  const IntervalVec4 band = ShadeBand(uniforms, InFront());
  EXPECT_TRUE(Holds(band.r, 0.64));
  EXPECT_GT(band.r.Width(), 0.0);
  EXPECT_LE(UlpsOf(band.r, 0.64), kSuperBibleBandUlps);
  EXPECT_EQ(band.a.lo(), 1.0);  // alpha is the literal 1
  EXPECT_EQ(band.a.hi(), 1.0);
}

TEST_P(ComposedSuperBibleTest, NormalsAreTransformedByMat3OfTheModelView) {
  // Under the scale (1,3,1) the normal (0,1,1) becomes (0,3,1); L = (0,0,1), so
  // N·L = 1/sqrt(10) = 0.31622776601683794 with a white diffuse albedo.
  ValueMap uniforms = BaseUniforms();
  uniforms["mv_matrix"] = Value::Mat4(ScaleY3());
  uniforms["diffuse_albedo"] = Value::Vec3({1.0, 1.0, 1.0});
  EXPECT_NEAR(Shade(uniforms, InFront(glm::vec3(0.0f, 1.0f, 1.0f))).r, 0.31622776601683794,
              kSuperBibleTolerance);
}

TEST_P(ComposedSuperBibleTest, InverseTransposeOptionTransformsNormalsByTheNormalMatrix) {
  // The inverse transpose diag(1, 1/3, 1) turns (0,1,1) into (0,1/3,1):
  // N·L = 1/sqrt(1/9 + 1) = 3/sqrt(10) = 0.9486832980505138, not the 0.316 above.
  ValueMap uniforms = BaseUniforms();
  uniforms["mv_matrix"] = Value::Mat4(ScaleY3());
  uniforms["diffuse_albedo"] = Value::Vec3({1.0, 1.0, 1.0});
  glm::dmat3 normal_matrix(1.0);
  normal_matrix[1][1] = 1.0 / 3.0;
  uniforms["scene.normal_matrix"] = Value::Mat3(normal_matrix);
  EXPECT_NEAR(Shade(uniforms, InFront(glm::vec3(0.0f, 1.0f, 1.0f)),
                    {Correction::kInverseTransposeNormal})
                  .r,
              0.9486832980505138, kSuperBibleTolerance);
}

TEST_P(ComposedSuperBibleTest, InverseTransposeOptionNeedsTheSceneNormalMatrix) {
  const auto model = Make(BaseUniforms(), {Correction::kInverseTransposeNormal});
  ASSERT_FALSE(model);
  EXPECT_EQ(model.error().message,
            "reference model '" + name() + "' needs uniform 'scene.normal_matrix' (mat3)");
}

TEST_P(ComposedSuperBibleTest, ModelViewNormalTransformNeedsNoSceneQuantity) {
  // BaseUniforms has no scene.normal_matrix.
  const auto model = Make(BaseUniforms(), {});
  EXPECT_TRUE(model) << model.error().message;
}

TEST_P(ComposedSuperBibleTest, PositionIsTheProjectionTimesTheEyeSpacePosition) {
  // mv_matrix translates (1,1,1,1) by (1,2,3) to (2,3,4,1); proj_matrix doubles x, y, z.
  ValueMap uniforms = BaseUniforms();
  glm::dmat4 model_view(1.0);
  model_view[3] = glm::dvec4(1.0, 2.0, 3.0, 1.0);
  glm::dmat4 projection(2.0);
  projection[3][3] = 1.0;
  uniforms["mv_matrix"] = Value::Mat4(model_view);
  uniforms["proj_matrix"] = Value::Mat4(projection);
  const auto model = Make(uniforms);
  ASSERT_TRUE(model);
  std::vector<double> varyings(static_cast<std::size_t>(GetParam().varying_count));
  Vertex vertex = InFront();
  vertex.position = glm::vec4(1.0f);
  EXPECT_EQ((*model)->Vertex(vertex, varyings.data()), glm::dvec4(4.0, 6.0, 8.0, 1.0));
}

TEST_P(ComposedSuperBibleTest, AllVaryingsAreSmooth) {
  const auto model = Make(BaseUniforms());
  ASSERT_TRUE(model);
  EXPECT_EQ((*model)->varyings(),
            std::vector<Interpolation>(static_cast<std::size_t>(GetParam().varying_count),
                                       Interpolation::kSmooth));
}

TEST_P(ComposedSuperBibleTest, IsNamedAfterItsShader) {
  const auto model = Make(BaseUniforms());
  ASSERT_TRUE(model);
  EXPECT_EQ((*model)->name(), GetParam().name);
}

TEST_P(ComposedSuperBibleTest, MissingUniformIsAnErrorNamingIt) {
  ValueMap uniforms = BaseUniforms();
  uniforms.erase(std::string(GetParam().required));
  const auto model = Make(uniforms);
  ASSERT_FALSE(model);
  EXPECT_EQ(model.error().message, "reference model '" + name() + "' needs uniform '" +
                                       std::string(GetParam().required) + "' (" +
                                       std::string(GetParam().required_type) + ")");
}

// The test name's suffix: the model's name.
std::string CaseName(const ::testing::TestParamInfo<SuperBibleCase>& test) {
  return std::string(test.param.name);
}

INSTANTIATE_TEST_SUITE_P(GouraudAndPhong, ComposedSuperBibleTest, ::testing::ValuesIn(kCases),
                         CaseName);

}  // namespace
}  // namespace superbible_formula

namespace gouraud_formula {
namespace {

// What only the gouraud model does: lighting per vertex, with an ambient term. What it shares with
// phong is in the superbible section above.

using testing::InFront;
using testing::kSuperBibleBands;

// Identity transforms, the light at the eye (the origin), diffuse albedo (0.5, 0.25, 1),
// specular and ambient off.
ValueMap BaseUniforms() { return testing::SuperBibleUniforms(/*ambient=*/true); }

// The fragment colour of `vertex` shaded with its own varyings; the bands are checked to hold it.
glm::dvec4 Shade(const ValueMap& uniforms, const Vertex& vertex) {
  return testing::ShadeExample(MakeGouraudModel, uniforms, vertex);
}

TEST(ComposedGouraudTest, VaryingsAreTheColourLitAtTheVertex) {
  // L = normalize((0,0,0) - (0,0,-2)) = (0,0,1) = N: diffuse 1 · (0.5, 0.25, 1).
  const auto model = MakeGouraudModel(BaseUniforms());
  ASSERT_TRUE(model);
  std::vector<double> varyings(kGouraudVaryingCount);
  (*model)->Vertex(InFront(), varyings.data());
  EXPECT_EQ(varyings, (std::vector<double>{0.5, 0.25, 1.0}));
}

TEST(ComposedGouraudTest, ColourIsAmbientPlusDiffusePlusSpecularUnsaturated) {
  // L = V = N: R = V, so diffuse 1 · 0.5 and specular 1^1 · 0.75; with ambient 0.5,
  // r = 0.5 + 0.5 + 0.75 = 1.75, not clamped.
  ValueMap uniforms = BaseUniforms();
  uniforms["ambient"] = Value::Vec3({0.5, 0.5, 0.5});
  uniforms["specular_albedo"] = Value::Vec3({0.75, 0.75, 0.75});
  EXPECT_EQ(Shade(uniforms, InFront()).r, 1.75);
}

TEST(ComposedGouraudTest, FragmentWritesTheInterpolatedColourWithAlphaOne) {
  const auto model = MakeGouraudModel(BaseUniforms());
  ASSERT_TRUE(model);
  const double varyings[kGouraudVaryingCount] = {0.25, 0.5, 0.75};
  EXPECT_EQ((*model)->Fragment(varyings), glm::dvec4(0.25, 0.5, 0.75, 1.0));
  kSuperBibleBands.FragmentBand(**model, varyings);
}

TEST(ComposedGouraudTest, AmbientMustBeTheShadersVec3) {
  // The scene quantity "ambient" is a vec4; gouraud.vert declares its own vec3 ambient.
  ValueMap uniforms = BaseUniforms();
  uniforms["ambient"] = Value::Vec4(glm::dvec4(0.1));
  const auto model = MakeGouraudModel(uniforms);
  ASSERT_FALSE(model);
  EXPECT_EQ(model.error().message, "reference model 'gouraud' needs uniform 'ambient' (vec3)");
}

}  // namespace
}  // namespace gouraud_formula

namespace phong_formula {
namespace {

// What only the phong model does: the vectors interpolated, normalised and lit per fragment,
// without an ambient term. What it shares with gouraud is in the superbible section
// above.

using testing::InFront;
using testing::kSuperBibleBands;

// Identity transforms, the light at the eye (the origin), diffuse albedo (0.5, 0.25, 1),
// specular off.
ValueMap BaseUniforms() { return testing::SuperBibleUniforms(/*ambient=*/false); }

// The fragment colour of `vertex` shaded with its own varyings; the bands are checked to hold it.
glm::dvec4 Shade(const ValueMap& uniforms, const Vertex& vertex) {
  return testing::ShadeExample(MakePhongModel, uniforms, vertex);
}

TEST(ComposedPhongTest, VaryingsAreTheUnnormalisedEyeSpaceNormalLightAndViewVectors) {
  // mv_matrix 2·I moves (0,0,-1) to P = (0,0,-2) and scales the normal to N = (0,0,2); with the
  // light at (0,1,0), L = (0,1,0) - P = (0,1,2); V = -P = (0,0,2).
  ValueMap uniforms = BaseUniforms();
  glm::dmat4 model_view(2.0);
  model_view[3][3] = 1.0;
  uniforms["mv_matrix"] = Value::Mat4(model_view);
  uniforms["light_pos"] = Value::Vec3({0.0, 1.0, 0.0});
  const auto model = MakePhongModel(uniforms);
  ASSERT_TRUE(model);
  std::vector<double> varyings(kPhongVaryingCount);
  Vertex vertex = InFront();
  vertex.position = glm::vec4(0.0f, 0.0f, -1.0f, 1.0f);
  (*model)->Vertex(vertex, varyings.data());
  EXPECT_EQ(varyings, (std::vector<double>{0.0, 0.0, 2.0, 0.0, 1.0, 2.0, 0.0, 0.0, 2.0}));
}

TEST(ComposedPhongTest, ColourIsDiffusePlusSpecularWithoutAmbientUnsaturated) {
  // L = V = N: diffuse 1 · 0.5 plus specular 1^1 · 0.75 = 1.25, not clamped.
  ValueMap uniforms = BaseUniforms();
  uniforms["specular_albedo"] = Value::Vec3({0.75, 0.75, 0.75});
  EXPECT_EQ(Shade(uniforms, InFront()).r, 1.25);
}

TEST(ComposedPhongTest, AlphaIsOne) { EXPECT_EQ(Shade(BaseUniforms(), InFront()).a, 1.0); }

TEST(ComposedPhongTest, InterpolatedVectorsAreNormalisedPerFragment) {
  // N = (0,0,0.5), L = (0,0,3), V = (0,0,5) normalise to (0,0,1) each: diffuse 1 · 0.5.
  const auto model = MakePhongModel(BaseUniforms());
  ASSERT_TRUE(model);
  const double varyings[kPhongVaryingCount] = {0.0, 0.0, 0.5, 0.0, 0.0, 3.0, 0.0, 0.0, 5.0};
  EXPECT_EQ((*model)->Fragment(varyings).r, 0.5);
  kSuperBibleBands.FragmentBand(**model, varyings);
}

}  // namespace
}  // namespace phong_formula

}  // namespace shadecheck::reference
