#include "reference/gouraud_model.h"

#include <cmath>
#include <cstddef>
#include <memory>
#include <vector>

#include <glm/glm.hpp>
#include <gtest/gtest.h>

#include "tests/support/band_check.h"

namespace shadecheck::reference {
namespace {

constexpr double kTolerance = 1e-15;  // a few ULP of values near 1; the arithmetic is in double

// Identity transforms, the light at the eye (the origin), diffuse albedo (0.5, 0.25, 1),
// specular and ambient off. view_matrix is left out: the shader declares it but does not use it.
ValueMap BaseUniforms() {
  return {
      {"mv_matrix", Value::Mat4(glm::dmat4(1.0))},
      {"proj_matrix", Value::Mat4(glm::dmat4(1.0))},
      {"light_pos", Value::Vec3({0.0, 0.0, 0.0})},
      {"diffuse_albedo", Value::Vec3({0.5, 0.25, 1.0})},
      {"specular_albedo", Value::Vec3({0.0, 0.0, 0.0})},
      {"specular_power", Value::Float(1.0)},
      {"ambient", Value::Vec3({0.0, 0.0, 0.0})},
  };
}

// A vertex 2 in front of the eye, at (0,0,-2), with normal `normal` (toward the eye by default).
Vertex InFront(glm::vec3 normal = glm::vec3(0.0f, 0.0f, 1.0f)) {
  return Vertex{glm::vec4(0.0f, 0.0f, -2.0f, 1.0f), normal, glm::vec4(1.0f)};
}

// Widest band, in float ULPs of the value, of a varying or channel of the examples below: measured
// 283, at the specular 0.64 = (R·V)^2: reflect(-L, N) = -L + 2·(N·L)·N cancels (R.z = 1.6 - 0.8),
// so the 40-ULP band of N·L (both vectors normalised) becomes 136 ULPs of R.z, 160 of R·V, and
// squaring doubles it; interval arithmetic also takes L and N, each used twice, as independent.
// Diffuse only, 42.
constexpr double kBandUlps = 320;
constexpr testing::BandCheck kBands{kBandUlps};
using testing::Holds;
using testing::ShadeBand;
using testing::UlpsOf;

// The fragment colour of `vertex` shaded with its own varyings (no interpolation); the bands
// are checked to hold it (ShadeBoth).
glm::dvec4 Shade(const ValueMap& uniforms, const Vertex& vertex, const ModelOptions& options = {}) {
  const auto model = MakeGouraudModel(uniforms, options);
  EXPECT_TRUE(model) << model.error().message;
  return kBands.ShadeBoth(**model, vertex);
}

// The colour band of `vertex` shaded with its own varying bands.
IntervalVec4 ShadeBand(const ValueMap& uniforms, const Vertex& vertex,
                       const ModelOptions& options = {}) {
  const auto model = MakeGouraudModel(uniforms, options);
  EXPECT_TRUE(model) << model.error().message;
  return ShadeBand(**model, vertex);
}

// mv_matrix scaling by (1, 3, 1), as in the lecture's non-uniform-scale defect.
glm::dmat4 ScaleY3() {
  glm::dmat4 m(1.0);
  m[1][1] = 3.0;
  return m;
}

TEST(GouraudModelTest, VaryingsAreTheColourLitAtTheVertex) {
  // L = normalize((0,0,0) - (0,0,-2)) = (0,0,1) = N: diffuse 1 · (0.5, 0.25, 1).
  const auto model = MakeGouraudModel(BaseUniforms());
  ASSERT_TRUE(model);
  std::vector<double> varyings(kGouraudVaryingCount);
  (*model)->Vertex(InFront(), varyings.data());
  EXPECT_EQ(varyings, (std::vector<double>{0.5, 0.25, 1.0}));
}

TEST(GouraudModelTest, DiffuseIsTheCosineTimesTheAlbedo) {
  // Light at (0,1.2,-0.4): L = normalize(0,1.2,1.6) = (0,0.6,0.8), N·L = 0.8;
  // 0.8 · (0.5, 0.25, 1) = (0.4, 0.2, 0.8).
  ValueMap uniforms = BaseUniforms();
  uniforms["light_pos"] = Value::Vec3({0.0, 1.2, -0.4});
  const glm::dvec4 color = Shade(uniforms, InFront());
  EXPECT_NEAR(color.r, 0.4, kTolerance);
  EXPECT_NEAR(color.g, 0.2, kTolerance);
  EXPECT_NEAR(color.b, 0.8, kTolerance);
}

TEST(GouraudModelTest, SpecularIsTheReflectedCosineToThePowerTimesTheAlbedo) {
  // L = (0,0.6,0.8) as above: R = reflect(-L, N) = (0,-0.6,-0.8) + 2 · 0.8 · (0,0,1)
  // = (0,-0.6,0.8); V = (0,0,1): R·V = 0.8, to the power 2 is 0.64;
  // 0.64 · (1, 0.5, 0.25) = (0.64, 0.32, 0.16), no diffuse albedo.
  ValueMap uniforms = BaseUniforms();
  uniforms["light_pos"] = Value::Vec3({0.0, 1.2, -0.4});
  uniforms["diffuse_albedo"] = Value::Vec3({0.0, 0.0, 0.0});
  uniforms["specular_albedo"] = Value::Vec3({1.0, 0.5, 0.25});
  uniforms["specular_power"] = Value::Float(2.0);
  const glm::dvec4 color = Shade(uniforms, InFront());
  EXPECT_NEAR(color.r, 0.64, kTolerance);
  EXPECT_NEAR(color.g, 0.32, kTolerance);
  EXPECT_NEAR(color.b, 0.16, kTolerance);
}

TEST(GouraudModelTest, ColourIsAmbientPlusDiffusePlusSpecularUnsaturated) {
  // L = V = N: R = V, so diffuse 1 · 0.5 and specular 1^1 · 0.75; with ambient 0.5,
  // r = 0.5 + 0.5 + 0.75 = 1.75, not clamped.
  ValueMap uniforms = BaseUniforms();
  uniforms["ambient"] = Value::Vec3({0.5, 0.5, 0.5});
  uniforms["specular_albedo"] = Value::Vec3({0.75, 0.75, 0.75});
  EXPECT_EQ(Shade(uniforms, InFront()).r, 1.75);
}

TEST(GouraudModelTest, BandOfALitVertexIsAFewUlpsWide) {
  // The specular example: R·V = 0.8 squared, times the albedo 1: r = 0.64, from the vertex stage.
  ValueMap uniforms = BaseUniforms();
  uniforms["light_pos"] = Value::Vec3({0.0, 1.2, -0.4});
  uniforms["diffuse_albedo"] = Value::Vec3({0.0, 0.0, 0.0});
  uniforms["specular_albedo"] = Value::Vec3({1.0, 0.5, 0.25});
  uniforms["specular_power"] = Value::Float(2.0);
  const IntervalVec4 band = ShadeBand(uniforms, InFront());
  EXPECT_TRUE(Holds(band.r, 0.64));
  EXPECT_GT(band.r.Width(), 0.0);
  EXPECT_LE(UlpsOf(band.r, 0.64), kBandUlps);
  EXPECT_EQ(band.a.lo(), 1.0);  // alpha is the literal 1
  EXPECT_EQ(band.a.hi(), 1.0);
}

TEST(GouraudModelTest, FragmentWritesTheInterpolatedColourWithAlphaOne) {
  const auto model = MakeGouraudModel(BaseUniforms());
  ASSERT_TRUE(model);
  const double varyings[kGouraudVaryingCount] = {0.25, 0.5, 0.75};
  EXPECT_EQ((*model)->Fragment(varyings), glm::dvec4(0.25, 0.5, 0.75, 1.0));
  kBands.FragmentBand(**model, varyings);
}

TEST(GouraudModelTest, NormalsAreTransformedByMat3OfTheModelView) {
  // Under the scale (1,3,1) the normal (0,1,1) becomes (0,3,1); L = (0,0,1), so
  // N·L = 1/sqrt(10) = 0.31622776601683794 with a white diffuse albedo.
  ValueMap uniforms = BaseUniforms();
  uniforms["mv_matrix"] = Value::Mat4(ScaleY3());
  uniforms["diffuse_albedo"] = Value::Vec3({1.0, 1.0, 1.0});
  EXPECT_NEAR(Shade(uniforms, InFront(glm::vec3(0.0f, 1.0f, 1.0f))).r, 0.31622776601683794,
              kTolerance);
}

TEST(GouraudModelTest, InverseTransposeOptionTransformsNormalsByTheNormalMatrix) {
  // The inverse transpose diag(1, 1/3, 1) turns (0,1,1) into (0,1/3,1):
  // N·L = 1/sqrt(1/9 + 1) = 3/sqrt(10) = 0.9486832980505138, not the 0.316 above.
  ValueMap uniforms = BaseUniforms();
  uniforms["mv_matrix"] = Value::Mat4(ScaleY3());
  uniforms["diffuse_albedo"] = Value::Vec3({1.0, 1.0, 1.0});
  glm::dmat3 normal_matrix(1.0);
  normal_matrix[1][1] = 1.0 / 3.0;
  uniforms["scene.normal_matrix"] = Value::Mat3(normal_matrix);
  EXPECT_NEAR(Shade(uniforms, InFront(glm::vec3(0.0f, 1.0f, 1.0f)),
                    {{"normal_transform", "inverse_transpose"}})
                  .r,
              0.9486832980505138, kTolerance);
}

TEST(GouraudModelTest, InverseTransposeOptionNeedsTheSceneNormalMatrix) {
  const auto model = MakeGouraudModel(BaseUniforms(), {{"normal_transform", "inverse_transpose"}});
  ASSERT_FALSE(model);
  EXPECT_EQ(model.error().message,
            "reference model 'gouraud' needs uniform 'scene.normal_matrix' (mat3)");
}

TEST(GouraudModelTest, ModelViewNormalTransformNeedsNoSceneQuantity) {
  // BaseUniforms has no scene.normal_matrix.
  const auto model = MakeGouraudModel(BaseUniforms(), {{"normal_transform", "model_view"}});
  EXPECT_TRUE(model) << model.error().message;
}

TEST(GouraudModelTest, PositionIsTheProjectionTimesTheEyeSpacePosition) {
  // mv_matrix translates (1,1,1,1) by (1,2,3) to (2,3,4,1); proj_matrix doubles x, y, z.
  ValueMap uniforms = BaseUniforms();
  glm::dmat4 model_view(1.0);
  model_view[3] = glm::dvec4(1.0, 2.0, 3.0, 1.0);
  glm::dmat4 projection(2.0);
  projection[3][3] = 1.0;
  uniforms["mv_matrix"] = Value::Mat4(model_view);
  uniforms["proj_matrix"] = Value::Mat4(projection);
  const auto model = MakeGouraudModel(uniforms);
  ASSERT_TRUE(model);
  std::vector<double> varyings(kGouraudVaryingCount);
  Vertex vertex = InFront();
  vertex.position = glm::vec4(1.0f);
  EXPECT_EQ((*model)->Vertex(vertex, varyings.data()), glm::dvec4(4.0, 6.0, 8.0, 1.0));
}

TEST(GouraudModelTest, AllVaryingsAreSmooth) {
  const auto model = MakeGouraudModel(BaseUniforms());
  ASSERT_TRUE(model);
  EXPECT_EQ((*model)->varyings(),
            std::vector<Interpolation>(kGouraudVaryingCount, Interpolation::kSmooth));
}

TEST(GouraudModelTest, IsNamedGouraud) {
  const auto model = MakeGouraudModel(BaseUniforms());
  ASSERT_TRUE(model);
  EXPECT_EQ((*model)->name(), "gouraud");
}

TEST(GouraudModelTest, MissingUniformIsAnErrorNamingIt) {
  ValueMap uniforms = BaseUniforms();
  uniforms.erase("specular_power");
  const auto model = MakeGouraudModel(uniforms);
  ASSERT_FALSE(model);
  EXPECT_EQ(model.error().message,
            "reference model 'gouraud' needs uniform 'specular_power' (float)");
}

TEST(GouraudModelTest, AmbientMustBeTheShadersVec3) {
  // The scene quantity "ambient" is a vec4; gouraud.vert declares its own vec3 ambient.
  ValueMap uniforms = BaseUniforms();
  uniforms["ambient"] = Value::Vec4(glm::dvec4(0.1));
  const auto model = MakeGouraudModel(uniforms);
  ASSERT_FALSE(model);
  EXPECT_EQ(model.error().message, "reference model 'gouraud' needs uniform 'ambient' (vec3)");
}

TEST(GouraudModelTest, BadOptionValueIsAnErrorListingTheChoices) {
  const auto model = MakeGouraudModel(BaseUniforms(), {{"normal_transform", "foo"}});
  ASSERT_FALSE(model);
  EXPECT_EQ(model.error().message,
            "option 'normal_transform' of reference model 'gouraud' takes \"model_view\" or "
            "\"inverse_transpose\", not \"foo\"");
}

TEST(GouraudModelTest, UnknownOptionIsAnErrorListingTheOptions) {
  const auto model = MakeGouraudModel(BaseUniforms(), {{"x", "true"}});
  ASSERT_FALSE(model);
  EXPECT_EQ(model.error().message,
            "reference model 'gouraud' has no option 'x' (options: normal_transform)");
}

}  // namespace
}  // namespace shadecheck::reference
