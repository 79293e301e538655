// What the two SuperBible models share (the compositions of reference/composition.h): Phong's
// reflection model with albedos, the normal transform and its option, the vertex position and the
// uniforms' errors. One suite run on each of gouraud (lit per vertex) and phong (lit per fragment);
// what only one of them does is in gouraud_model_test.cc and phong_model_test.cc.
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>
#include <gtest/gtest.h>

#include "tests/support/lecture_models.h"
#include "tests/support/superbible_examples.h"

namespace shadecheck::reference {
namespace {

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

class SuperBibleModelTest : public ::testing::TestWithParam<SuperBibleCase> {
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

TEST_P(SuperBibleModelTest, DiffuseIsTheCosineTimesTheAlbedo) {
  // Light at (0,1.2,-0.4): L = normalize(0,1.2,1.6) = (0,0.6,0.8), N·L = 0.8;
  // 0.8 · (0.5, 0.25, 1) = (0.4, 0.2, 0.8).
  ValueMap uniforms = BaseUniforms();
  uniforms["light_pos"] = Value::Vec3({0.0, 1.2, -0.4});
  const glm::dvec4 color = Shade(uniforms, InFront());
  EXPECT_NEAR(color.r, 0.4, kSuperBibleTolerance);
  EXPECT_NEAR(color.g, 0.2, kSuperBibleTolerance);
  EXPECT_NEAR(color.b, 0.8, kSuperBibleTolerance);
}

TEST_P(SuperBibleModelTest, SpecularIsTheReflectedCosineToThePowerTimesTheAlbedo) {
  // L = (0,0.6,0.8) as above: R = reflect(-L, N) = (0,-0.6,-0.8) + 2 · 0.8 · (0,0,1)
  // = (0,-0.6,0.8); V = (0,0,1): R·V = 0.8, to the power 2 is 0.64;
  // 0.64 · (1, 0.5, 0.25) = (0.64, 0.32, 0.16), no diffuse albedo.
  const ValueMap uniforms = SpecularExample();
  const glm::dvec4 color = Shade(uniforms, InFront());
  EXPECT_NEAR(color.r, 0.64, kSuperBibleTolerance);
  EXPECT_NEAR(color.g, 0.32, kSuperBibleTolerance);
  EXPECT_NEAR(color.b, 0.16, kSuperBibleTolerance);
}

TEST_P(SuperBibleModelTest, BandOfALitVertexOrPixelIsAFewUlpsWide) {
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

TEST_P(SuperBibleModelTest, NormalsAreTransformedByMat3OfTheModelView) {
  // Under the scale (1,3,1) the normal (0,1,1) becomes (0,3,1); L = (0,0,1), so
  // N·L = 1/sqrt(10) = 0.31622776601683794 with a white diffuse albedo.
  ValueMap uniforms = BaseUniforms();
  uniforms["mv_matrix"] = Value::Mat4(ScaleY3());
  uniforms["diffuse_albedo"] = Value::Vec3({1.0, 1.0, 1.0});
  EXPECT_NEAR(Shade(uniforms, InFront(glm::vec3(0.0f, 1.0f, 1.0f))).r, 0.31622776601683794,
              kSuperBibleTolerance);
}

TEST_P(SuperBibleModelTest, InverseTransposeOptionTransformsNormalsByTheNormalMatrix) {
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

TEST_P(SuperBibleModelTest, InverseTransposeOptionNeedsTheSceneNormalMatrix) {
  const auto model = Make(BaseUniforms(), {Correction::kInverseTransposeNormal});
  ASSERT_FALSE(model);
  EXPECT_EQ(model.error().message,
            "reference model '" + name() + "' needs uniform 'scene.normal_matrix' (mat3)");
}

TEST_P(SuperBibleModelTest, ModelViewNormalTransformNeedsNoSceneQuantity) {
  // BaseUniforms has no scene.normal_matrix.
  const auto model = Make(BaseUniforms(), {});
  EXPECT_TRUE(model) << model.error().message;
}

TEST_P(SuperBibleModelTest, PositionIsTheProjectionTimesTheEyeSpacePosition) {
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

TEST_P(SuperBibleModelTest, AllVaryingsAreSmooth) {
  const auto model = Make(BaseUniforms());
  ASSERT_TRUE(model);
  EXPECT_EQ((*model)->varyings(),
            std::vector<Interpolation>(static_cast<std::size_t>(GetParam().varying_count),
                                       Interpolation::kSmooth));
}

TEST_P(SuperBibleModelTest, IsNamedAfterItsShader) {
  const auto model = Make(BaseUniforms());
  ASSERT_TRUE(model);
  EXPECT_EQ((*model)->name(), GetParam().name);
}

TEST_P(SuperBibleModelTest, MissingUniformIsAnErrorNamingIt) {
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

INSTANTIATE_TEST_SUITE_P(GouraudAndPhong, SuperBibleModelTest, ::testing::ValuesIn(kCases),
                         CaseName);

}  // namespace
}  // namespace shadecheck::reference
