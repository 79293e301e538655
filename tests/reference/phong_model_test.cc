// What only the phong model does: the vectors interpolated, normalised and lit per fragment,
// without an ambient term. What it shares with gouraud is in superbible_model_test.cc.

#include <memory>
#include <vector>

#include <glm/glm.hpp>
#include <gtest/gtest.h>

#include "tests/support/lecture_models.h"
#include "tests/support/superbible_examples.h"

namespace shadecheck::reference {
namespace {

using testing::InFront;
using testing::kSuperBibleBands;

// Identity transforms, the light at the eye (the origin), diffuse albedo (0.5, 0.25, 1),
// specular off.
ValueMap BaseUniforms() { return testing::SuperBibleUniforms(/*ambient=*/false); }

// The fragment colour of `vertex` shaded with its own varyings; the bands are checked to hold it.
glm::dvec4 Shade(const ValueMap& uniforms, const Vertex& vertex) {
  return testing::ShadeExample(MakePhongModel, uniforms, vertex);
}

TEST(PhongModelTest, VaryingsAreTheUnnormalisedEyeSpaceNormalLightAndViewVectors) {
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

TEST(PhongModelTest, ColourIsDiffusePlusSpecularWithoutAmbientUnsaturated) {
  // L = V = N: diffuse 1 · 0.5 plus specular 1^1 · 0.75 = 1.25, not clamped.
  ValueMap uniforms = BaseUniforms();
  uniforms["specular_albedo"] = Value::Vec3({0.75, 0.75, 0.75});
  EXPECT_EQ(Shade(uniforms, InFront()).r, 1.25);
}

TEST(PhongModelTest, AlphaIsOne) { EXPECT_EQ(Shade(BaseUniforms(), InFront()).a, 1.0); }

TEST(PhongModelTest, InterpolatedVectorsAreNormalisedPerFragment) {
  // N = (0,0,0.5), L = (0,0,3), V = (0,0,5) normalise to (0,0,1) each: diffuse 1 · 0.5.
  const auto model = MakePhongModel(BaseUniforms());
  ASSERT_TRUE(model);
  const double varyings[kPhongVaryingCount] = {0.0, 0.0, 0.5, 0.0, 0.0, 3.0, 0.0, 0.0, 5.0};
  EXPECT_EQ((*model)->Fragment(varyings).r, 0.5);
  kSuperBibleBands.FragmentBand(**model, varyings);
}

}  // namespace
}  // namespace shadecheck::reference
