#include "reference/flat_model.h"

#include <memory>
#include <vector>

#include <glm/glm.hpp>
#include <gtest/gtest.h>

namespace shadecheck::reference {
namespace {

// Identity MVP.
ValueMap Uniforms() { return {{"MVPMatrix", Value::Mat4(glm::dmat4(1.0))}}; }

TEST(FlatModelTest, VertexColourPassesThroughUnlit) {
  // No light, no saturation: (0.25, 0.5, 0.75, 0.125) comes out as it went in.
  const auto model = MakeFlatModel(Uniforms());
  ASSERT_TRUE(model) << model.error().message;
  std::vector<double> varyings(kFlatVaryingCount);
  (*model)->Vertex(Vertex{glm::vec4(0.0f, 0.0f, 0.0f, 1.0f), glm::vec3(0.0f),
                          glm::vec4(0.25f, 0.5f, 0.75f, 0.125f)},
                   varyings.data());
  EXPECT_EQ((*model)->Fragment(varyings.data()), glm::dvec4(0.25, 0.5, 0.75, 0.125));
}

TEST(FlatModelTest, BandsAreTheVertexColourExactly) {
  // The colour is a vertex attribute, a float, passed through: a point at every stage.
  const auto model = MakeFlatModel(Uniforms());
  ASSERT_TRUE(model) << model.error().message;
  const glm::vec4 color(0.25f, 0.5f, 0.75f, 0.1f);
  std::vector<Interval> varyings(kFlatVaryingCount);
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

TEST(FlatModelTest, VaryingsAreTheFourColourChannelsFlat) {
  const auto model = MakeFlatModel(Uniforms());
  ASSERT_TRUE(model);
  EXPECT_EQ((*model)->varyings(),
            std::vector<Interpolation>(kFlatVaryingCount, Interpolation::kFlat));
}

TEST(FlatModelTest, PositionIsTheMvpTimesTheVertexPosition) {
  // Scaling by 2 maps (1, 2, 3, 1) to (2, 4, 6, 1).
  glm::dmat4 mvp(2.0);
  mvp[3][3] = 1.0;
  const auto model = MakeFlatModel({{"MVPMatrix", Value::Mat4(mvp)}});
  ASSERT_TRUE(model);
  std::vector<double> varyings(kFlatVaryingCount);
  EXPECT_EQ(
      (*model)->Vertex(Vertex{glm::vec4(1.0f, 2.0f, 3.0f, 1.0f), glm::vec3(0.0f), glm::vec4(1.0f)},
                       varyings.data()),
      glm::dvec4(2.0, 4.0, 6.0, 1.0));
}

TEST(FlatModelTest, IsNamedFlat) {
  const auto model = MakeFlatModel(Uniforms());
  ASSERT_TRUE(model);
  EXPECT_EQ((*model)->name(), "flat");
}

TEST(FlatModelTest, MissingMvpIsAnErrorNamingIt) {
  const auto model = MakeFlatModel(ValueMap{});
  ASSERT_FALSE(model);
  EXPECT_EQ(model.error().message, "reference model 'flat' needs uniform 'MVPMatrix' (mat4)");
}

TEST(FlatModelTest, AnyOptionIsAnError) {
  const auto model = MakeFlatModel(Uniforms(), {{"renormalize_normal", "true"}});
  ASSERT_FALSE(model);
  EXPECT_EQ(model.error().message,
            "reference model 'flat' has no option 'renormalize_normal' (options: none)");
}

}  // namespace
}  // namespace shadecheck::reference
