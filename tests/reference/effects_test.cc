// The effect set's names, and the counts that show a model evaluates only the terms it is given.
#include "reference/effects.h"

#include <array>
#include <cstdint>
#include <memory>

#include <glm/glm.hpp>
#include <gtest/gtest.h>

#include "reference/model.h"
#include "tests/support/lecture_models.h"

namespace shadecheck::reference {
namespace {

using enum Effect;

TEST(EffectSetTest, NamesRoundTripInEffectOrder) {
  const EffectSet set{kSpotCone, kAmbient, kFog};
  EXPECT_EQ(set.Describe(), "ambient, spot_cone, fog");
  for (int i = 0; i < kEffectCount; ++i) {
    const auto effect = static_cast<Effect>(i);
    EXPECT_EQ(EffectNamed(EffectName(effect)), effect);
  }
  EXPECT_EQ(EffectNamed("glow"), std::nullopt);
  EXPECT_EQ(EffectSet{}.Describe(), "none");
  EXPECT_EQ((set - EffectSet{kFog}).Describe(), "ambient, spot_cone");
}

// The spot shader's uniforms: a light in front of a quad at the origin, every term non-zero.
ValueMap SpotUniforms() {
  return {
      {"MVPMatrix", Value::Mat4(glm::dmat4(1.0))},
      {"MVMatrix", Value::Mat4(glm::dmat4(1.0))},
      {"NormalMatrix", Value::Mat3(glm::dmat3(1.0))},
      {"Ambient", Value::Vec3(glm::dvec3(0.2))},
      {"LightColor", Value::Vec3(glm::dvec3(1.0))},
      {"LightPosition", Value::Vec3({0.0, 0.0, 2.0})},
      {"EyeDirection", Value::Vec3({0.0, 0.0, 1.0})},
      {"ConstantAttenuation", Value::Float(0.5)},
      {"LinearAttenuation", Value::Float(0.2)},
      {"QuadraticAttenuation", Value::Float(0.1)},
      {"ConeDirection", Value::Vec3({0.0, 0.0, -1.0})},
      {"SpotCosCutoff", Value::Float(0.5)},
      {"SpotExponent", Value::Float(2.0)},
      {"Shininess", Value::Float(8.0)},
      {"Strength", Value::Float(1.0)},
  };
}

// Runs the vertex and fragment stage (value and band) of one vertex through the spot model with
// `effects`, returning how often each effect's term was evaluated.
std::array<std::uint64_t, kEffectCount> CountsOf(EffectSet effects) {
  auto model = LectureModel("spot", SpotUniforms(), effects);
  EXPECT_TRUE(model) << model.error().message;
  if (!model) return {};
  const Vertex vertex{glm::vec4(0.1f, 0.0f, 0.0f, 1.0f), glm::vec3(0.0f, 0.0f, 1.0f),
                      glm::vec4(0.8f)};
  t_effect_evaluations = {};
  std::vector<double> varyings((*model)->varyings().size());
  std::vector<Interval> bands(varyings.size());
  (*model)->Vertex(vertex, varyings.data());
  (*model)->VertexBand(vertex, bands.data());
  (*model)->Fragment(varyings.data());
  (*model)->FragmentBand(bands.data());
  return t_effect_evaluations;
}

std::uint64_t Count(const std::array<std::uint64_t, kEffectCount>& counts, Effect effect) {
  return counts[static_cast<std::size_t>(effect)];
}

TEST(EffectCountTest, EveryTermOfTheSpotModelIsEvaluatedWhenAllAreGiven) {
  const auto counts = CountsOf(EffectSet::All());
  for (const Effect effect : {kAmbient, kDiffuse, kSpecular, kAttenuation, kSpotCone, kSaturation}) {
    EXPECT_EQ(Count(counts, effect), 2u) << EffectName(effect);  // once in double, once banded
  }
}

TEST(EffectCountTest, AmbientOnlyEvaluatesNoLightTerm) {
  const auto counts = CountsOf({kAmbient, kSpotCone, kSaturation, kSmooth});
  EXPECT_EQ(Count(counts, kAmbient), 2u);
  for (const Effect effect : {kDiffuse, kSpecular, kAttenuation, kSpotCone, kFog}) {
    EXPECT_EQ(Count(counts, effect), 0u) << EffectName(effect);
  }
}

TEST(EffectCountTest, EachLightingEffectAddsOnlyItsOwnTerm) {
  const EffectSet base{kAmbient, kSpotCone, kSaturation, kSmooth};
  const auto diffuse = CountsOf(base | EffectSet{kDiffuse});
  EXPECT_EQ(Count(diffuse, kDiffuse), 2u);
  EXPECT_EQ(Count(diffuse, kSpecular), 0u);
  EXPECT_EQ(Count(diffuse, kAttenuation), 0u);
  const auto specular = CountsOf(base | EffectSet{kDiffuse, kSpecular});
  EXPECT_EQ(Count(specular, kSpecular), 2u);
  EXPECT_EQ(Count(specular, kAttenuation), 0u);
  const auto attenuated = CountsOf(base | EffectSet{kDiffuse, kSpecular, kAttenuation});
  EXPECT_EQ(Count(attenuated, kAttenuation), 2u);
  EXPECT_EQ(Count(attenuated, kSpotCone), 2u);
}

TEST(EffectCountTest, SkippedTermsLeaveTheValueAsTheirNeutralSetUpGives) {
  // Attenuation (1, 0, 0) gives 1: the value without the attenuation effect is the same.
  ValueMap uniforms = SpotUniforms();
  uniforms["ConstantAttenuation"] = Value::Float(1.0);
  uniforms["LinearAttenuation"] = Value::Float(0.0);
  uniforms["QuadraticAttenuation"] = Value::Float(0.0);
  auto all = LectureModel("spot", uniforms);
  auto without = LectureModel("spot", uniforms,
                           {kAmbient, kDiffuse, kSpecular, kSpotCone, kSaturation, kSmooth});
  ASSERT_TRUE(all && without);
  const Vertex vertex{glm::vec4(0.1f, 0.0f, 0.0f, 1.0f), glm::vec3(0.0f, 0.0f, 1.0f),
                      glm::vec4(0.8f)};
  std::vector<double> a((*all)->varyings().size()), b(a.size());
  (*all)->Vertex(vertex, a.data());
  (*without)->Vertex(vertex, b.data());
  const glm::dvec4 with_value = (*all)->Fragment(a.data());
  const glm::dvec4 without_value = (*without)->Fragment(b.data());
  EXPECT_EQ(with_value, without_value);
  EXPECT_GT(with_value.r, 0.2 * 0.8);  // lit beyond the ambient
}

TEST(EffectCountTest, MakeModelRejectsEffectsTheModelLacksOrCannotDrop) {
  const auto fog = LectureModel("spot", SpotUniforms(), EffectSet{kAmbient, kSpotCone, kFog});
  ASSERT_FALSE(fog);
  EXPECT_EQ(fog.error().message, "reference model 'spot' does not implement fog");
  const auto no_cone = LectureModel("spot", SpotUniforms(), EffectSet{kAmbient, kSaturation, kSmooth});
  ASSERT_FALSE(no_cone);
  EXPECT_EQ(no_cone.error().message, "reference model 'spot' always simulates spot_cone");
}

}  // namespace
}  // namespace shadecheck::reference
