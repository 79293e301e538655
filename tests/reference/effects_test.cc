// The effect set's names, and the effects a lecture model accepts.
#include "reference/effects.h"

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

TEST(EffectSetTest, MakeModelRejectsEffectsTheModelLacksOrCannotDrop) {
  // Refused before any uniform is read.
  const auto fog = LectureModel("spot", {}, EffectSet{kAmbient, kSpotCone, kFog});
  ASSERT_FALSE(fog);
  EXPECT_EQ(fog.error().message, "reference model 'spot' does not implement fog");
  const auto no_cone = LectureModel("spot", {}, EffectSet{kAmbient, kSaturation, kSmooth});
  ASSERT_FALSE(no_cone);
  EXPECT_EQ(no_cone.error().message, "reference model 'spot' always simulates spot_cone");
}

}  // namespace
}  // namespace shadecheck::reference
