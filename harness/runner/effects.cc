#include "harness/runner/effects.h"

#include <array>
#include <string>
#include <utility>

#include "reference/composition.h"

namespace shadecheck {
namespace {

using reference::Effect;
using reference::EffectSet;

/// Quantity name prefixes and the effect they feed, most specific first.
constexpr std::array<std::pair<std::string_view, Effect>, 9> kQuantityEffects = {{
    {"light.half_vector", Effect::kSpecular},
    {"light.constant_attenuation", Effect::kAttenuation},
    {"light.linear_attenuation", Effect::kAttenuation},
    {"light.quadratic_attenuation", Effect::kAttenuation},
    {"light.cone_direction", Effect::kSpotCone},
    {"light.spot_", Effect::kSpotCone},
    {"light.", Effect::kDiffuse},
    {"material.", Effect::kSpecular},
    {"ambient", Effect::kAmbient},
}};

/// Effects a scene can declare that a shader may lack; the others (saturation, interpolation,
/// the depth test) belong to the shader or the pipeline.
constexpr EffectSet kLightingEffects = {Effect::kAmbient,     Effect::kDiffuse,  Effect::kSpecular,
                                        Effect::kAttenuation, Effect::kSpotCone, Effect::kFog};

/// DeclaredEffects, counting the default light (of a file without [[light]]) or not.
EffectSet Declared(const CaseSpec& spec, const ShaderBinding& binding, bool with_default_light) {
  const Scene& scene = spec.scene;
  EffectSet declared;
  if (scene.ambient.r != 0 || scene.ambient.g != 0 || scene.ambient.b != 0) {
    declared.Add(Effect::kAmbient);
  }
  if (with_default_light || !scene.default_light) {
    for (const Light& light : scene.lights) {
      if (light.color == glm::dvec3(0.0)) continue;
      declared.Add(Effect::kDiffuse);
      if (scene.material.strength != 0) declared.Add(Effect::kSpecular);
      if (light.kind != LightKind::kDirectional && light.attenuation != glm::dvec3(1.0, 0.0, 0.0)) {
        declared.Add(Effect::kAttenuation);
      }
      if (light.kind == LightKind::kSpot) declared.Add(Effect::kSpotCone);
    }
  }
  if (scene.fog) declared.Add(Effect::kFog);
  if (scene.depth_test) declared.Add(Effect::kDepthTest);
  for (const auto& [uniform, value] : spec.overrides) {
    const auto bound = binding.uniforms.find(uniform);
    if (bound == binding.uniforms.end()) continue;
    if (const std::optional<Effect> effect = QuantityEffect(bound->second)) declared.Add(*effect);
  }
  return declared;
}

}  // namespace

std::optional<Effect> QuantityEffect(std::string_view quantity) {
  if (quantity.starts_with("fog.")) return Effect::kFog;
  for (const auto& [prefix, effect] : kQuantityEffects) {
    if (quantity.starts_with(prefix)) return effect;
  }
  return std::nullopt;
}

EffectSet DeclaredEffects(const CaseSpec& spec, const ShaderBinding& binding) {
  return Declared(spec, binding, /*with_default_light=*/true);
}

Result<EffectSet> CaseEffects(const CaseSpec& spec, const ShaderBinding& binding) {
  if (!binding.model) return Fail(spec.path + ": shader '" + spec.shader + "' has no model");
  const EffectSet implemented = reference::ComposedEffects(*binding.model);
  const EffectSet required = reference::RequiredComposedEffects(*binding.model);
  const EffectSet declared = DeclaredEffects(spec, binding);
  // The defaults every scene has (an ambient light; a white directional light where the file has
  // no [[light]]) light the shaders that implement them and are no declaration the others must
  // honour.
  const EffectSet explicit_effects =
      Declared(spec, binding, /*with_default_light=*/false) - EffectSet{Effect::kAmbient};
  const EffectSet unsupported = (explicit_effects & kLightingEffects) - implemented;
  if (!unsupported.empty()) {
    return Fail(spec.path + ": the scene declares " + unsupported.Describe() + ", which shader '" +
                spec.shader + "' does not implement (it implements " + implemented.Describe() +
                ")");
  }
  EffectSet simulated = (declared & implemented) | required;
  if (spec.scene.depth_test) simulated.Add(Effect::kDepthTest);
  return simulated;
}

}  // namespace shadecheck
