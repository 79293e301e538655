// The composed evaluator evaluates the terms of the effects it is given and no other: each term's
// evaluations, counted by its observer.
#include "reference/composed_evaluator.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <gtest/gtest.h>

#include "reference/model.h"
#include "tests/support/lecture_models.h"

namespace shadecheck::reference::composed {
namespace {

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

using Counts = std::array<std::uint64_t, kEffectCount>;

// An observer that counts each term the evaluator tells it of.
struct TermCounter {
  Counts* counts;
  void Note(Effect effect) const { ++(*counts)[static_cast<std::size_t>(effect)]; }
};

// Runs the vertex and fragment stage (value and band) of one vertex through the lecture's spot
// formula with `effects`, as MakeModel gives them to its evaluator, returning how often each
// effect's term was evaluated.
Counts CountsOf(EffectSet effects) {
  const Result<ComposedInputs> inputs = ReadComposedInputs(Lecture("spot"), SpotUniforms());
  EXPECT_TRUE(inputs) << inputs.error().message;
  if (!inputs) return {};
  const Composition& c = inputs->composition;
  const Result<EffectSet> evaluated = EvaluatedEffects(c, effects);
  EXPECT_TRUE(evaluated) << evaluated.error().message;
  if (!evaluated) return {};
  effects = *evaluated;
  const VaryingLayout layout(c);
  const ComposedUniforms<Interval> bands_in = AsInterval(inputs->uniforms);
  Counts counts{};
  const Evaluator<double, TermCounter> values(c, inputs->uniforms, layout, effects, {&counts});
  const Evaluator<Interval, TermCounter> bands(c, bands_in, layout, effects, {&counts});
  const Vertex vertex{glm::vec4(0.1f, 0.0f, 0.0f, 1.0f), glm::vec3(0.0f, 0.0f, 1.0f),
                      glm::vec4(0.8f)};
  std::vector<double> varyings(static_cast<std::size_t>(layout.count));
  std::vector<Interval> varying_bands(varyings.size());
  values.Vertex(vertex, varyings.data());
  bands.Vertex(vertex, varying_bands.data());
  values.Fragment(varyings.data(), nullptr);
  bands.Fragment(varying_bands.data(), nullptr);
  return counts;
}

std::uint64_t Count(const Counts& counts, Effect effect) {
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

// The models' own evaluator holds an observer of no size: counting costs them nothing.
static_assert(sizeof(Evaluator<double>) < sizeof(Evaluator<double, TermCounter>));

TEST(ComposedInputsTest, ReadsTheFormulasUniformsOrNamesTheMissingOne) {
  const Result<ComposedInputs> inputs = ReadComposedInputs(Lecture("spot"), SpotUniforms());
  ASSERT_TRUE(inputs) << inputs.error().message;
  EXPECT_EQ(inputs->uniforms.shininess, 8.0);
  const Result<ComposedInputs> missing = ReadComposedInputs(Lecture("spot"), {});
  ASSERT_FALSE(missing);
  EXPECT_NE(missing.error().message.find("spot"), std::string::npos) << missing.error().message;
}

}  // namespace
}  // namespace shadecheck::reference::composed
