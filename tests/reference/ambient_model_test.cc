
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

TEST(AmbientModelTest, ColourIsModulatedByTheAmbientLight) {
  // (0.5, 0.25, 1, 1) · (0.5, 0.5, 0.5, 1) = (0.25, 0.125, 0.5, 1), all exact.
  const glm::dvec4 color =
      Shade(Uniforms({0.5, 0.5, 0.5, 1.0}), glm::vec4(0.5f, 0.25f, 1.0f, 1.0f));
  EXPECT_EQ(color, glm::dvec4(0.25, 0.125, 0.5, 1.0));
}

TEST(AmbientModelTest, AlphaIsModulatedToo) {
  // Alpha 1 · ambient alpha 0.5 = 0.5.
  const glm::dvec4 color = Shade(Uniforms({1.0, 1.0, 1.0, 0.5}), glm::vec4(1.0f));
  EXPECT_EQ(color.a, 0.5);
}

TEST(AmbientModelTest, ProductSaturatesAtOne) {
  // (0.75, 0.25, 0.5, 1) · 2 = (1.5, 0.5, 1, 2) -> (1, 0.5, 1, 1).
  const glm::dvec4 color =
      Shade(Uniforms({2.0, 2.0, 2.0, 2.0}), glm::vec4(0.75f, 0.25f, 0.5f, 1.0f));
  EXPECT_EQ(color, glm::dvec4(1.0, 0.5, 1.0, 1.0));
}

TEST(AmbientModelTest, BandOfAnExactProductIsAPoint) {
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

TEST(AmbientModelTest, BandOfARoundedProductIsItsTwoFloats) {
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

TEST(AmbientModelTest, VaryingsAreTheFourColourChannelsSmooth) {
  const auto model = MakeAmbientModel(Uniforms(glm::dvec4(1.0)));
  ASSERT_TRUE(model);
  EXPECT_EQ((*model)->varyings(),
            std::vector<Interpolation>(kAmbientVaryingCount, Interpolation::kSmooth));
}

TEST(AmbientModelTest, PositionIsTheMvpTimesTheVertexPosition) {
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

TEST(AmbientModelTest, IsNamedAmbient) {
  const auto model = MakeAmbientModel(Uniforms(glm::dvec4(1.0)));
  ASSERT_TRUE(model);
  EXPECT_EQ((*model)->name(), "ambient");
}

TEST(AmbientModelTest, MissingAmbientIsAnErrorNamingIt) {
  ValueMap uniforms = Uniforms(glm::dvec4(1.0));
  uniforms.erase("Ambient");
  const auto model = MakeAmbientModel(uniforms);
  ASSERT_FALSE(model);
  EXPECT_EQ(model.error().message, "reference model 'ambient' needs uniform 'Ambient' (vec4)");
}

TEST(AmbientModelTest, AmbientOfTheWrongTypeIsAnErrorNamingIt) {
  // directional.frag declares Ambient as vec3; ambient.frag needs vec4.
  ValueMap uniforms = Uniforms(glm::dvec4(1.0));
  uniforms["Ambient"] = Value::Vec3(glm::dvec3(1.0));
  const auto model = MakeAmbientModel(uniforms);
  ASSERT_FALSE(model);
  EXPECT_EQ(model.error().message, "reference model 'ambient' needs uniform 'Ambient' (vec4)");
}

}  // namespace
}  // namespace shadecheck::reference
