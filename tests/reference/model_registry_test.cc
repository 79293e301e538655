#include <cmath>
#include <cstddef>
#include <random>
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>
#include <gtest/gtest.h>

#include "reference/model.h"
#include "tests/support/lecture_models.h"

namespace shadecheck::reference {
namespace {

TEST(ModelRegistryTest, LectureModelNamesAreSorted) {
  EXPECT_EQ(LectureModelNames(),
            (std::vector<std::string_view>{"ambient", "directional", "flat", "fog", "gouraud",
                                           "phong", "point", "point_vertex", "smooth", "spot"}));
}

TEST(ModelRegistryTest, MakeModelBuildsTheModelOfThatName) {
  const ValueMap uniforms = {
      {"MVPMatrix", Value::Mat4(glm::dmat4(1.0))},
      {"Ambient", Value::Vec4(glm::dvec4(1.0))},
  };
  const auto model = LectureModel("ambient", uniforms);
  ASSERT_TRUE(model) << model.error().message;
  EXPECT_EQ((*model)->name(), "ambient");
}

TEST(ModelRegistryTest, EvaluatedEffectsAreAllWhenEveryTermIsAskedFor) {
  const Composition spot = Lecture("spot");
  EXPECT_EQ(*EvaluatedEffects(spot, EffectSet::All()), EffectSet::All());
  EXPECT_EQ(*EvaluatedEffects(spot, ComposedEffects(spot)), EffectSet::All());
  const EffectSet fewer = ComposedEffects(spot) - EffectSet{Effect::kSpecular};
  EXPECT_EQ(*EvaluatedEffects(spot, fewer), fewer);
  const Result<EffectSet> fog = EvaluatedEffects(spot, fewer | EffectSet{Effect::kFog});
  ASSERT_FALSE(fog);
  EXPECT_EQ(fog.error().message, "reference model 'spot' does not implement fog");
}

TEST(ModelRegistryTest, MakeModelPassesOnTheModelsError) {
  const auto model = LectureModel("ambient", ValueMap{});
  ASSERT_FALSE(model);
  EXPECT_EQ(model.error().message, "reference model 'ambient' needs uniform 'MVPMatrix' (mat4)");
}

TEST(ModelRegistryTest, EveryNamedModelIsBuiltUnderItsName) {
  // Each model's own error names it, so an empty uniform map tells which model was built.
  for (const std::string_view name : LectureModelNames()) {
    const auto model = LectureModel(name, ValueMap{});
    ASSERT_FALSE(model) << name;
    EXPECT_TRUE(model.error().message.starts_with("reference model '" + std::string(name) +
                                                  "' needs uniform "))
        << model.error().message;
  }
}

// Random float uniforms for every model at once (each takes the names it needs): transforms
// in [-2, 2], colours in [0, 2], factors in [0, 1], exponents in [0, 40]; Ambient is the vec4
// of the ambient model when `ambient_vec4`, the vec3 of the others otherwise.
ValueMap RandomUniforms(std::mt19937& random, bool ambient_vec4) {
  std::uniform_real_distribution<float> signed_unit(-2.0f, 2.0f), unit(0.0f, 1.0f),
      exponent(0.0f, 40.0f);
  const auto vec3 = [&] {
    return glm::dvec3(signed_unit(random), signed_unit(random), signed_unit(random));
  };
  const auto colour = [&] { return glm::abs(vec3()); };
  const auto mat3 = [&] {
    glm::dmat3 m;
    for (int c = 0; c < 3; ++c) m[c] = vec3();
    return m;
  };
  const auto mat4 = [&] {
    glm::dmat4 m;
    for (int c = 0; c < 4; ++c) m[c] = glm::dvec4(vec3(), signed_unit(random));
    return m;
  };
  return {
      {"MVPMatrix", Value::Mat4(mat4())},
      {"MVMatrix", Value::Mat4(mat4())},
      {"NormalMatrix", Value::Mat3(mat3())},
      {"Ambient",
       ambient_vec4 ? Value::Vec4(glm::dvec4(colour(), unit(random))) : Value::Vec3(colour())},
      {"LightColor", Value::Vec3(colour())},
      {"LightDirection", Value::Vec3(vec3())},
      {"HalfVector", Value::Vec3(vec3())},
      {"LightPosition", Value::Vec3(vec3())},
      {"EyeDirection", Value::Vec3(vec3())},
      {"Shininess", Value::Float(exponent(random))},
      {"Strength", Value::Float(unit(random))},
      {"ConstantAttenuation", Value::Float(unit(random))},
      {"LinearAttenuation", Value::Float(unit(random))},
      {"QuadraticAttenuation", Value::Float(unit(random))},
      {"ConeDirection", Value::Vec3(vec3())},
      {"SpotCosCutoff", Value::Float(signed_unit(random) / 2)},
      {"SpotExponent", Value::Float(exponent(random) / 4)},
      {"VP", Value::Mat4(mat4())},
      {"enable_fog", Value::Int(1)},
      {"fog_color",
       Value::Vec4(glm::dvec4(unit(random), unit(random), unit(random), unit(random)))},
      {"mv_matrix", Value::Mat4(mat4())},
      {"proj_matrix", Value::Mat4(mat4())},
      {"light_pos", Value::Vec3(vec3())},
      {"diffuse_albedo", Value::Vec3(colour())},
      {"specular_albedo", Value::Vec3(colour())},
      {"specular_power", Value::Float(exponent(random))},
      {"ambient", Value::Vec3(colour())},
  };
}

// Whether `band` holds the double `value` (an undefined band holds anything, NaN where it may be).
bool Holds(const Interval& band, double value) {
  if (band.undefined()) return true;
  if (std::isnan(value)) return band.may_be_nan();
  return band.lo() <= value && value <= band.hi();
}

TEST(ModelRegistryTest, BandsHoldTheDoubleValuesOnRandomFloatInputs) {
  // Each model's VertexBand holds its Vertex varyings, and FragmentBand on those bands holds the
  // Fragment colour, for random float uniforms and vertices.
  std::mt19937 random(20240611);
  std::uniform_real_distribution<float> signed_unit(-2.0f, 2.0f), unit(0.0f, 1.0f);
  for (int trial = 0; trial < 200; ++trial) {
    const Vertex vertex{
        glm::vec4(signed_unit(random), signed_unit(random), signed_unit(random), 1.0f),
        glm::vec3(signed_unit(random), signed_unit(random), signed_unit(random)),
        glm::vec4(unit(random), unit(random), unit(random), unit(random))};
    for (const std::string_view name : LectureModelNames()) {
      const auto model = LectureModel(name, RandomUniforms(random, name == "ambient"));
      ASSERT_TRUE(model) << model.error().message;
      const std::size_t count = (*model)->varyings().size();
      std::vector<double> varyings(count);
      std::vector<Interval> bands(count);
      (*model)->Vertex(vertex, varyings.data());
      (*model)->VertexBand(vertex, bands.data());
      for (std::size_t i = 0; i < count; ++i) {
        EXPECT_TRUE(Holds(bands[i], varyings[i])) << name << " trial " << trial << " varying " << i;
      }
      const glm::dvec4 color = (*model)->Fragment(varyings.data());
      const IntervalVec4 band = (*model)->FragmentBand(bands.data());
      for (glm::length_t i = 0; i < 4; ++i) {
        EXPECT_TRUE(Holds(band[i], color[i])) << name << " trial " << trial << " channel " << i;
      }
    }
  }
}

TEST(ModelRegistryTest, UnknownModelIsAnErrorListingTheKnownNames) {
  const auto model = LectureModel("toon", ValueMap{});
  ASSERT_FALSE(model);
  EXPECT_EQ(model.error().message,
            "unknown reference model 'toon' (known: ambient, directional, flat, fog, gouraud, "
            "phong, point, point_vertex, smooth, spot)");
}

}  // namespace
}  // namespace shadecheck::reference
