#include "tests/reference/legacy/legacy_variant.h"

#include <cmath>

#include <gtest/gtest.h>

namespace shadecheck::reference::legacy {
namespace {

const glm::dvec3 kNormal(0.0, 0.0, 1.0);
const glm::dvec3 kBelow = glm::normalize(glm::dvec3(1.0, 0.0, -1.0));  // under the horizon
const glm::dvec3 kToLight = glm::normalize(glm::dvec3(1.0, 0.0, 1.0));
const glm::dvec3 kToEye(0.0, 0.0, 1.0);

TEST(LightingVariantTest, DefaultIsTheShadersTerms) {
  const LightingVariant none;
  EXPECT_EQ(VariantDiffuse(none, kNormal, kBelow), 0.0);
  const glm::dvec3 half = glm::normalize(kToLight + kToEye);
  EXPECT_EQ(VariantSpecular(none, kNormal, kToLight, half, kToEye, 8.0),
            BlinnPhongSpecular(kNormal, half, 8.0));
}

TEST(LightingVariantTest, UnclampedDiffuseGoesNegativeBelowTheHorizon) {
  const LightingVariant unclamped{.unclamped_diffuse = true};
  EXPECT_NEAR(VariantDiffuse(unclamped, kNormal, kBelow), -std::sqrt(0.5), 1e-15);
}

TEST(LightingVariantTest, NoSpecularIsZero) {
  const LightingVariant none{.no_specular = true};
  EXPECT_EQ(VariantSpecular(none, kNormal, kToLight, kNormal, kToEye, 1.0), 0.0);
}

TEST(LightingVariantTest, PhongSpecularUsesTheReflectedLight) {
  const LightingVariant phong{.phong_specular = true};
  // R = reflect(-L, N) = (-1, 0, 1)/sqrt 2; R.V = 1/sqrt 2.
  EXPECT_NEAR(VariantSpecular(phong, kNormal, kToLight, kNormal, kToEye, 2.0), 0.5, 1e-15);
}

}  // namespace
}  // namespace shadecheck::reference::legacy
