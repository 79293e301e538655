// A case's effect set: what its scene declares, checked against its shader's model.
#include "harness/runner/effects.h"

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

namespace shadecheck {
namespace {

using reference::Effect;
using reference::EffectSet;

ShaderBinding Binding(const std::string& shader) {
  auto binding =
      LoadBinding(std::filesystem::path(SHADECHECK_SOURCE_DIR) / "shaders" / (shader + ".toml"));
  EXPECT_TRUE(binding) << binding.error().message;
  return binding ? *binding : ShaderBinding{};
}

CaseSpec Spec(const std::string& shader) {
  CaseSpec spec;
  spec.id = shader + "/test";
  spec.shader = shader;
  spec.path = "cases/" + shader + "/test.toml";
  spec.scene.objects.emplace_back();
  return spec;
}

Light SpotLight() {
  Light light;
  light.kind = LightKind::kSpot;
  light.attenuation = {0.5, 0.2, 0.1};
  return light;
}

TEST(CaseEffectsTest, AmbientOnlySceneSimulatesNoLightTerm) {
  const auto effects = CaseEffects(Spec("directional"), Binding("directional"));
  ASSERT_TRUE(effects) << effects.error().message;
  EXPECT_EQ(effects->Describe(), "ambient, saturation, smooth");
}

TEST(CaseEffectsTest, EachDeclarationAddsItsEffect) {
  CaseSpec spec = Spec("spot");
  EXPECT_EQ(CaseEffects(spec, Binding("spot"))->Describe(),
            "ambient, spot_cone, saturation, smooth");  // the cone cannot be switched off
  spec.scene.lights.push_back(SpotLight());
  spec.scene.material.strength = 0.0;
  EXPECT_EQ(CaseEffects(spec, Binding("spot"))->Describe(),
            "ambient, diffuse, attenuation, spot_cone, saturation, smooth");
  spec.scene.material.strength = 1.0;
  spec.scene.lights.front().attenuation = {1.0, 0.0, 0.0};
  spec.scene.ambient = glm::dvec4(0.0, 0.0, 0.0, 1.0);
  spec.scene.depth_test = true;
  EXPECT_EQ(CaseEffects(spec, Binding("spot"))->Describe(),
            "diffuse, specular, spot_cone, saturation, depth_test, smooth");
}

TEST(CaseEffectsTest, FogIsSimulatedOnlyWhereDeclared) {
  CaseSpec spec = Spec("fog");
  EXPECT_FALSE(CaseEffects(spec, Binding("fog"))->Has(Effect::kFog));
  spec.scene.fog = true;
  EXPECT_TRUE(CaseEffects(spec, Binding("fog"))->Has(Effect::kFog));
}

TEST(CaseEffectsTest, AnOverriddenUniformDeclaresItsEffect) {
  CaseSpec spec = Spec("directional");
  spec.overrides["LightColor"] = UniformOverride{};
  EXPECT_TRUE(CaseEffects(spec, Binding("directional"))->Has(Effect::kDiffuse));
  EXPECT_EQ(QuantityEffect("light.spot_cos_cutoff"), Effect::kSpotCone);
  EXPECT_EQ(QuantityEffect("light.half_vector_eye"), Effect::kSpecular);
  EXPECT_EQ(QuantityEffect("light.linear_attenuation"), Effect::kAttenuation);
  EXPECT_EQ(QuantityEffect("mvp"), std::nullopt);
}

TEST(CaseEffectsTest, AnEffectTheShaderLacksIsAnError) {
  CaseSpec spec = Spec("directional");
  spec.scene.lights.push_back(SpotLight());
  const auto effects = CaseEffects(spec, Binding("directional"));
  ASSERT_FALSE(effects);
  EXPECT_EQ(effects.error().message,
            "cases/directional/test.toml: the scene declares attenuation, spot_cone, which shader "
            "'directional' does not implement (it implements ambient, diffuse, specular, "
            "saturation, smooth)");
  CaseSpec fog = Spec("point");
  fog.scene.fog = true;
  ASSERT_FALSE(CaseEffects(fog, Binding("point")));
}

}  // namespace
}  // namespace shadecheck
