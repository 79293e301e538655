// The vertex-colour models, flat and smooth: one suite run on each (they differ only in how the
// colour varyings are interpolated, and in their names).

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>
#include <gtest/gtest.h>

#include "tests/support/lecture_models.h"

namespace shadecheck::reference {
namespace {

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

class VertexColourModelTest : public ::testing::TestWithParam<VertexColourCase> {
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

TEST_P(VertexColourModelTest, VertexColourPassesThroughUnlit) {
  // No light, no saturation: (0.25, 0.5, 0.75, 0.125) comes out as it went in.
  const auto model = Make(Uniforms());
  ASSERT_TRUE(model) << model.error().message;
  std::vector<double> varyings(varying_count());
  (*model)->Vertex(Vertex{glm::vec4(0.0f, 0.0f, 0.0f, 1.0f), glm::vec3(0.0f),
                          glm::vec4(0.25f, 0.5f, 0.75f, 0.125f)},
                   varyings.data());
  EXPECT_EQ((*model)->Fragment(varyings.data()), glm::dvec4(0.25, 0.5, 0.75, 0.125));
}

TEST_P(VertexColourModelTest, BandsAreTheVertexColourExactly) {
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

TEST_P(VertexColourModelTest, VaryingsAreTheFourColourChannelsInterpolatedAsDeclared) {
  const auto model = Make(Uniforms());
  ASSERT_TRUE(model);
  EXPECT_EQ((*model)->varyings(),
            std::vector<Interpolation>(varying_count(), GetParam().interpolation));
}

TEST_P(VertexColourModelTest, PositionIsTheMvpTimesTheVertexPosition) {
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

TEST_P(VertexColourModelTest, IsNamedAfterItsShader) {
  const auto model = Make(Uniforms());
  ASSERT_TRUE(model);
  EXPECT_EQ((*model)->name(), GetParam().name);
}

TEST_P(VertexColourModelTest, MissingMvpIsAnErrorNamingIt) {
  const auto model = Make(ValueMap{});
  ASSERT_FALSE(model);
  EXPECT_EQ(model.error().message,
            "reference model '" + name() + "' needs uniform 'MVPMatrix' (mat4)");
}

// The test name's suffix: the model's name.
std::string CaseName(const ::testing::TestParamInfo<VertexColourCase>& test) {
  return std::string(test.param.name);
}

INSTANTIATE_TEST_SUITE_P(FlatAndSmooth, VertexColourModelTest, ::testing::ValuesIn(kCases),
                         CaseName);

}  // namespace
}  // namespace shadecheck::reference
