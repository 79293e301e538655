// A composition's own checks: which compositions are formulas the terms express
// (CheckComposition), and the effects each has and cannot switch off.
#include "reference/composition.h"

#include <optional>
#include <string>
#include <string_view>

#include <gtest/gtest.h>

#include "reference/effects.h"
#include "tests/support/lecture_models.h"

namespace shadecheck::reference {
namespace {

using enum Effect;

// The lecture composition `name`, which the test needs to exist.
Composition Lecture(std::string_view name) {
  Result<Composition> composition = LectureFormula(name);
  EXPECT_TRUE(composition) << composition.error().message;
  return composition ? *std::move(composition) : Composition{};
}

// "part: message" of CheckComposition(c), or "" when it accepts it.
std::string Complaint(const Composition& c) {
  const std::optional<PartError> error = CheckComposition(c);
  return error ? error->part + ": " + error->message : "";
}

TEST(CheckComposition, AcceptsEveryLectureComposition) {
  for (const std::string_view name : LectureModelNames()) {
    EXPECT_EQ(Complaint(Lecture(name)), "") << name;
  }
}

TEST(CheckComposition, APositionNeedsMvpOrProjectionAndModelView) {
  Composition c;
  EXPECT_EQ(Complaint(c), "mvp: gl_Position needs either mvp or both projection and model_view");
  c.projection = "P";
  EXPECT_EQ(Complaint(c), "mvp: gl_Position needs either mvp or both projection and model_view");
  c.model_view = "MV";
  EXPECT_EQ(Complaint(c), "");
}

TEST(CheckComposition, ALightWithNoTermToLightWithIsRefused) {
  Composition c = Lecture("directional");
  c.diffuse.form = DiffuseForm::kNone;
  c.specular.form = SpecularForm::kNone;
  EXPECT_EQ(Complaint(c), "light: a light needs a diffuse or specular term to light with");
}

TEST(CheckComposition, GatingTheSpecularNeedsADiffuseTerm) {
  Composition c = Lecture("point");
  ASSERT_TRUE(c.specular.gate);
  c.diffuse.form = DiffuseForm::kNone;
  EXPECT_EQ(Complaint(c), "specular.gate: gating by the diffuse term needs a diffuse term");
}

TEST(CheckComposition, ADirectionalLightNeedsItsDirection) {
  Composition c = Lecture("directional");
  c.light.direction.clear();
  EXPECT_EQ(Complaint(c), "light.direction: a directional light needs its direction");
}

TEST(CheckComposition, ACutoffConeNeedsAPointLightAndItsUniforms) {
  Composition directional = Lecture("directional");
  directional.cone.edge = ConeEdge::kCutoff;
  EXPECT_EQ(Complaint(directional), "cone: a cone needs a point light");
  Composition spot = Lecture("spot");
  spot.cone.exponent.clear();
  EXPECT_EQ(Complaint(spot), "cone: a cutoff cone needs cos_cutoff and exponent");
}

TEST(CheckComposition, FogNeedsItsColour) {
  Composition c = Lecture("fog");
  c.fog->color.clear();
  EXPECT_EQ(Complaint(c), "fog.color: the fog needs its colour");
}

TEST(ComposedEffects, AreTheTermsTheFormulaHasAndItsInterpolation) {
  EXPECT_EQ(ComposedEffects(Lecture("flat")), (EffectSet{kFlat}));
  EXPECT_EQ(ComposedEffects(Lecture("smooth")), (EffectSet{kSmooth}));
  EXPECT_EQ(ComposedEffects(Lecture("directional")),
            (EffectSet{kAmbient, kDiffuse, kSpecular, kSaturation, kSmooth}));
  EXPECT_EQ(ComposedEffects(Lecture("spot")), (EffectSet{kAmbient, kDiffuse, kSpecular,
                                                         kAttenuation, kSpotCone, kSaturation,
                                                         kSmooth}));
  EXPECT_EQ(ComposedEffects(Lecture("fog")), (EffectSet{kFog, kSmooth}));
}

TEST(ComposedEffects, NeverIncludeTheDepthTest) {
  for (const std::string_view name : LectureModelNames()) {
    EXPECT_FALSE(ComposedEffects(Lecture(name)).Has(kDepthTest)) << name;
  }
}

TEST(RequiredComposedEffects, AreTheEffectsNoSceneSwitchesOff) {
  // The directional light's colour and strength scale its terms, and its ambient is the light's.
  EXPECT_EQ(RequiredComposedEffects(Lecture("directional")), (EffectSet{kSaturation, kSmooth}));
  // The cone has no uniform a scene could open.
  EXPECT_EQ(RequiredComposedEffects(Lecture("spot")), (EffectSet{kSpotCone, kSaturation, kSmooth}));
  // The vec4 ambient modulates the whole output.
  EXPECT_EQ(RequiredComposedEffects(Lecture("ambient")),
            (EffectSet{kAmbient, kSaturation, kSmooth}));
}

TEST(RequiredComposedEffects, ATermNoUniformScalesIsRequired) {
  Composition c = Lecture("directional");
  c.light.color.clear();
  c.diffuse.albedo = "Albedo";
  c.specular.albedo = "Albedo";
  EXPECT_TRUE(RequiredComposedEffects(c).Has(kDiffuse));
  EXPECT_FALSE(RequiredComposedEffects(c).Has(kSpecular));  // Strength still scales it
  c.specular.strength = {};
  EXPECT_TRUE(RequiredComposedEffects(c).Has(kSpecular));
}

TEST(RequiredComposedEffects, AreAlwaysAmongTheComposedEffects) {
  for (const std::string_view name : LectureModelNames()) {
    const Composition c = Lecture(name);
    EXPECT_TRUE((RequiredComposedEffects(c) - ComposedEffects(c)).empty()) << name;
  }
}

}  // namespace
}  // namespace shadecheck::reference
