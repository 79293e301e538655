// What only the gouraud model does: lighting per vertex, with an ambient term. What it shares with
// phong is in superbible_model_test.cc.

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
// specular and ambient off.
ValueMap BaseUniforms() { return testing::SuperBibleUniforms(/*ambient=*/true); }

// The fragment colour of `vertex` shaded with its own varyings; the bands are checked to hold it.
glm::dvec4 Shade(const ValueMap& uniforms, const Vertex& vertex) {
  return testing::ShadeExample(MakeGouraudModel, uniforms, vertex);
}

TEST(GouraudModelTest, VaryingsAreTheColourLitAtTheVertex) {
  // L = normalize((0,0,0) - (0,0,-2)) = (0,0,1) = N: diffuse 1 · (0.5, 0.25, 1).
  const auto model = MakeGouraudModel(BaseUniforms());
  ASSERT_TRUE(model);
  std::vector<double> varyings(kGouraudVaryingCount);
  (*model)->Vertex(InFront(), varyings.data());
  EXPECT_EQ(varyings, (std::vector<double>{0.5, 0.25, 1.0}));
}

TEST(GouraudModelTest, ColourIsAmbientPlusDiffusePlusSpecularUnsaturated) {
  // L = V = N: R = V, so diffuse 1 · 0.5 and specular 1^1 · 0.75; with ambient 0.5,
  // r = 0.5 + 0.5 + 0.75 = 1.75, not clamped.
  ValueMap uniforms = BaseUniforms();
  uniforms["ambient"] = Value::Vec3({0.5, 0.5, 0.5});
  uniforms["specular_albedo"] = Value::Vec3({0.75, 0.75, 0.75});
  EXPECT_EQ(Shade(uniforms, InFront()).r, 1.75);
}

TEST(GouraudModelTest, FragmentWritesTheInterpolatedColourWithAlphaOne) {
  const auto model = MakeGouraudModel(BaseUniforms());
  ASSERT_TRUE(model);
  const double varyings[kGouraudVaryingCount] = {0.25, 0.5, 0.75};
  EXPECT_EQ((*model)->Fragment(varyings), glm::dvec4(0.25, 0.5, 0.75, 1.0));
  kSuperBibleBands.FragmentBand(**model, varyings);
}

TEST(GouraudModelTest, AmbientMustBeTheShadersVec3) {
  // The scene quantity "ambient" is a vec4; gouraud.vert declares its own vec3 ambient.
  ValueMap uniforms = BaseUniforms();
  uniforms["ambient"] = Value::Vec4(glm::dvec4(0.1));
  const auto model = MakeGouraudModel(uniforms);
  ASSERT_FALSE(model);
  EXPECT_EQ(model.error().message, "reference model 'gouraud' needs uniform 'ambient' (vec3)");
}

}  // namespace
}  // namespace shadecheck::reference
